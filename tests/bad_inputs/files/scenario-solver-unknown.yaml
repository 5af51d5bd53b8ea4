speed_mps: 40
end_time_s: 0.01
solver: {name: rk4}
model: reference
