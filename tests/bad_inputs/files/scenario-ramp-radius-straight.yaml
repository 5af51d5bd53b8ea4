speed_mps: 40
end_time_s: 0.01
ramps: {radius_m: {rate: -20}}
model: reference
