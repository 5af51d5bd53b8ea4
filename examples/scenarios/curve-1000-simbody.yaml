# Curve R = 1000 m, superelevation 2 deg, 30 m/s, with the multibody (Simbody) model: the bogie
# settles on its curving equilibrium (wheelsets about 4.4 / 3.6 mm towards the outer rail).
# Compare with --model reference --set solver.name=bdf (docs/multibody-model.md, "Curve equilibrium").
name: curve-1000-simbody
model: simbody
model_file: models/cooperrider.urdf
parameters: report
table: report-equivalent
track: {radius_m: 1000, superelevation_deg: 2}
speed_mps: 30
end_time_s: 6
output_step_s: 0.01
solver: {name: rk-merson, rtol: 1.0e-7}
