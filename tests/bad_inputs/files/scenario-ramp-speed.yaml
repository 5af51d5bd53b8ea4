speed_mps: 30
end_time_s: 100
ramps: {speed_mps: {rate: -0.5}}
model: reference
