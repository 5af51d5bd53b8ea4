speed_mps: 60
end_time_s: 2
initial: {q1: 0.02}
model: reference
