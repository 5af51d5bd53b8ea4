# DYTSI's full car (a car body on two Cooperrider bogies, models/full-car.urdf, 66 states) on
# straight track at 130 m/s, above its linear critical speed: from a 1 mm lateral offset of the
# leading wheelset (ws1) both bogies settle on their hunting limit cycles. DYTSI's parameters
# (data/parameters/dytsi-full-car.yaml), its contact table with its cubic spline interpolation.
# docs/full-car.md explains every element.
name: full-car-130
model: simbody
model_file: models/full-car.urdf
parameters: dytsi-full-car
table: report-equivalent
table_interpolation: cubic
speed_mps: 130
end_time_s: 10
output_step_s: 0.001
initial: {ws1_y: 0.001}
simbody_solver: {name: erk4, rtol: 1.0e-5, atol: 1.0e-6}
analysis: {speeds_mps: "90:1:130"}
