speed_mps: 40
end_time_s: 0.01
analysis: {start_speed: 100}
model: reference
