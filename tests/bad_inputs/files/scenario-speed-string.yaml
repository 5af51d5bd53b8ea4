speed_mps: fast
end_time_s: 1
model: reference
