speed_mps: 40
end_time_s: 0
model: reference
