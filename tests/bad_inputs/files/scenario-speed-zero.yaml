speed_mps: 0
end_time_s: 1
model: reference
