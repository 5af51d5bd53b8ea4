# Report Fig. 5.21: critical speeds against curve radius at 2 deg superelevation. Run with
#   bogie sweep critical-speeds examples/scenarios/fig5-21-sweep.yaml --radii 600:100:3000 --jobs 2 --out out/fig5-21
# For each radius: the linear critical speed from the eigenvalues (scan 20:1:200 m/s, bisection to
# 0.01 m/s), then the nonlinear one from the hunting attractor 10 m/s above it, decelerating at
# 0.5 m/s per s (the report's protocol).
model: reference
track: {radius_m: 1000, superelevation_deg: 2}
speed_mps: 40
end_time_s: 10
output_step_s: 0.001
ramps: {speed_mps: {rate: -0.5}}
solver: {name: erk, rtol: 1.0e-8, atol: 1.0e-9}
simbody_solver: {name: erk4, rtol: 1.0e-5, atol: 1.0e-6}   # used by --model simbody
analysis: {speeds_mps: "20:1:200", settle_s: 10, window_s: 1.0, threshold_m: 1.0e-4, min_speed_mps: 15}
