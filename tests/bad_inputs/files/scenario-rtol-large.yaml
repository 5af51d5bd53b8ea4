speed_mps: 40
end_time_s: 0.01
solver: {rtol: 0.5}
model: reference
