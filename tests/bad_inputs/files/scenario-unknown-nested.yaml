speed_mps: 40
end_time_s: 0.01
track: {radius: 1000}
model: reference
