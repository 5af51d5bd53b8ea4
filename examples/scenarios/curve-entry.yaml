# The track as laid: 50 m of straight track, an 80 m clothoid transition (curvature and cant
# linear in s) into a right-hand curve R = 1000 m with 2 deg superelevation, then 400 m of the
# curve, at 30 m/s. The run ends at the end of the layout (530 m, 17.7 s). In the circular part the
# bogie settles where `bogie equilibrium` puts it at R = 1000 m, 2 deg, 30 m/s (front wheelset
# q1 = 4.353 mm). states.csv carries s_m; safety.csv the Y/Q, sum Y, wheel unloading and frame
# acceleration of every output (`bogie safety DIR` evaluates them against their limits).
name: curve-entry-30
model: reference
parameters: report
table: report-equivalent
track:
  layout:
    - {straight_m: 50}
    - {transition_m: 80, radius_m: 1000, superelevation_deg: 2}
    - {curve_m: 400}
speed_mps: 30
output_step_s: 0.001
solver: {name: erk, rtol: 1.0e-8}
simbody_solver: {name: erk4, rtol: 1.0e-5, atol: 1.0e-6}   # used by --model simbody
