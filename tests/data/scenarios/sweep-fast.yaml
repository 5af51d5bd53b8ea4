# A deliberately coarse and fast set-up for testing the sweep's mechanics (parallel runs, resume,
# shards), not its physics: coarse speed scan, 1 s settle, fast speed reduction, 5 ms output.
track: {radius_m: 2000, superelevation_deg: 2}
speed_mps: 40
end_time_s: 2
output_step_s: 0.005
ramps: {speed_mps: {rate: -5}}
solver: {name: bdf, rtol: 1.0e-6, atol: 1.0e-8}
analysis: {speeds_mps: "20:10:150", settle_s: 1, window_s: 0.5, min_speed_mps: 20}
model: reference
