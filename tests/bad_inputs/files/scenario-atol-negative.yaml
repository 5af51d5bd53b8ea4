speed_mps: 40
end_time_s: 0.01
solver: {atol: -1.0e-9}
model: reference
