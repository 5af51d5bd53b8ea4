"""Linear critical speed of the report's bogie against the primary lateral stiffness k1
(straight track, reference model): a parameter study in a few lines of the Python module.
    PYTHONPATH=build/python python3 examples/python/parameter_study.py"""
import numpy as np

import bogie

s = bogie.load_scenario("examples/scenarios/straight.yaml", model="reference")
k1_report = s.parameters["k1_N_per_m"]
speeds = np.arange(60, 200.01, 1.0)
print("k1 [MN/m]  linear critical speed [m/s]  frequency [Hz]")
for factor in (0.75, 1.0, 1.25, 1.5, 2.0):
    r = bogie.linear_critical_speed(s.with_values({"parameters.k1_N_per_m": factor * k1_report}),
                                    speeds)
    print(f"{factor * k1_report / 1e6:9.3f}  {r.speed_mps:27.2f}  {r.frequency_Hz:14.3f}")
