# Curve R = 1000 m, superelevation 2 deg, 30 m/s: the bogie settles to its curving equilibrium,
# shifted outwards, wheelsets yawed against the ideal radial yaw +-b/R (report Fig. 5.13/5.14).
name: curve-r1000-30
model: reference
parameters: report
table: report-equivalent
track: {radius_m: 1000, superelevation_deg: 2}
speed_mps: 30
end_time_s: 10
output_step_s: 0.001
solver: {name: erk, rtol: 1.0e-8}
simbody_solver: {name: erk4, rtol: 1.0e-5, atol: 1.0e-6}   # used by --model simbody
