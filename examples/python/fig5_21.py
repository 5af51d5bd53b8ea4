"""Report Fig. 5.21 from Python: linear critical speed against curve radius (2 deg
superelevation, reference model), plotted with matplotlib when it is installed (skipped
otherwise; the numbers are printed either way).
    PYTHONPATH=build/python python3 examples/python/fig5_21.py [OUT.png]
The nonlinear critical speeds of the figure take about 10 s a radius: set NONLINEAR=1 to add them."""
import os
import sys

import numpy as np

import bogie

scenario = bogie.load_scenario("examples/scenarios/fig5-21-sweep.yaml", model="reference")
radii = np.arange(600, 3000.1, 200)
nonlinear = os.environ.get("NONLINEAR") == "1"
linear, nonlin = [], []
print("radius [m]  linear [m/s]" + ("  nonlinear [m/s]" if nonlinear else ""))
for R in radii:
    s = scenario.with_values({"track.radius_m": float(R)})
    v = bogie.linear_critical_speed(s, np.arange(20, 200.01, 1.0)).speed_mps
    linear.append(v)
    line = f"{R:10.0f}  {v:12.2f}"
    if nonlinear:
        try:
            nonlin.append(bogie.nonlinear_critical_speed(s).speed_mps)
        except (bogie.SolverError, bogie.DerailmentError) as e:
            nonlin.append(float("nan"))
            print(f"  R = {R:.0f} m: {e}", file=sys.stderr)
        line += f"  {nonlin[-1]:15.2f}"
    print(line)

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    print("matplotlib is not installed: no figure (apt-get install python3-matplotlib)")
    sys.exit(0)
out = sys.argv[1] if len(sys.argv) > 1 else "fig5_21.png"
plt.plot(radii, linear, "o-", label="linear")
if nonlinear:
    plt.plot(radii, nonlin, "s-", label="nonlinear (ramp)")
plt.xlabel("curve radius [m]")
plt.ylabel("critical speed [m/s]")
plt.title("Critical speeds against radius, 2 deg (report Fig. 5.21)")
plt.grid(True)
plt.legend()
plt.savefig(out, dpi=100)
print("figure:", out)
