speed_mps: 40
end_time_s: 0.01
output_step_s: -0.001
model: reference
