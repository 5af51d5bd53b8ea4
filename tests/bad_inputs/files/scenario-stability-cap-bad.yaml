speed_mps: 40
end_time_s: 0.01
model: simbody
simbody_solver: {name: erk4, stability_step_cap: maybe}
