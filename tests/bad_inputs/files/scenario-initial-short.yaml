speed_mps: 40
end_time_s: 0.01
initial: {from: state-short.csv}
model: reference
