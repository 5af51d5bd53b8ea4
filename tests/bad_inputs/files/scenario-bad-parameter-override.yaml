speed_mps: 40
end_time_s: 0.01
model: reference
parameter_overrides:
  k1_N_per_m: 3.0e6
  D6_Nms_per_rad: 4.0e5
