# Straight track at 130 m/s, above the linear critical speed: from a 1 mm lateral offset of the
# front wheelset the bogie settles on the hunting limit cycle (report Fig. 5.3-5.8).
name: straight-130
model: reference
parameters: report
table: report-equivalent
speed_mps: 130
end_time_s: 10
output_step_s: 0.001
initial: {q1: 0.001}
solver: {name: erk, rtol: 1.0e-8}   # or bdf (CVODE), sdirk (ARKODE, as the report): slower
simbody_solver: {name: erk4, rtol: 1.0e-5, atol: 1.0e-6}   # used by --model simbody
