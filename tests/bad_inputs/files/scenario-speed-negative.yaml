speed_mps: -40
end_time_s: 1
model: reference
