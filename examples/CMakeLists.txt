# Example programs, one per track scenario (filled by the examples issue). Each example is also a
# ctest smoke test at a short end time.
