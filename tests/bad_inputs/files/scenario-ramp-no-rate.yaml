speed_mps: 40
end_time_s: 0.01
ramps: {speed_mps: {slope: 1}}
model: reference
