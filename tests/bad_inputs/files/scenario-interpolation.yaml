speed_mps: 40
end_time_s: 0.01
table_interpolation: quadratic
model: reference
