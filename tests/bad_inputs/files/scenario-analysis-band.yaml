speed_mps: 40
end_time_s: 0.01
analysis: {hunting_band_Hz: [20, 1]}
model: reference
