speed_mps: 40
end_time_s: 0.01
initial: {q15: 0.001}
model: reference
