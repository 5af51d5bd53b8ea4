speed_mps: 40
end_time_s: 0.01
analysis: {speeds_mps: "200:1:100"}
model: reference
