"""twst benchmark (`make bench`): the FMUs against `twst crossing`, accuracy and time side by side.

twst6.fmu is built into a temporary folder by the same code as `make fmu` and simulated by FMPy over
the rickshaw preset's bump under the rear-left wheel at 20 and 40 km/h, as tests/test_fmu.py does:

* Model Exchange, FMPy's CVode (rtol 1e-7, output every 1 ms), stock FMPy and with the workaround for
  FMPy's bug (its CVode right-hand side never applies the input table; see README, "Use the model in
  another tool");
* Co-Simulation, FMPy, communication steps of 2, 1 and 0.5 ms (inputs held over each step);

each against `twst crossing` (twst.analysis.crossing): relative error of the peak roll and of the
rear-left tyre's time in the air, and the wall time against the crossing's own.

Not a test: it prints numbers (the tests hold ME to 1e-4 and CS at 1 ms to 1e-3).
"""
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from fmpy import simulate_fmu
import fmpy.sundials

import twst
from twst.analysis import crossing
from twst.export import fmu
from twst.io import params
from twst.road.wheels import bump_under

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
from helpers import airborne, peak  # noqa: E402  (the figures tests/test_fmu.py checks, written once)

INPUTS = ("road_front", "road_rear_left", "road_rear_right")


def inputs_in_rhs(stock):
    def f(self, t, y, ydot, user_data):
        self.input.apply(t, discrete=False)
        return stock(self, t, y, ydot, user_data)
    return f


def main():
    model = twst.TWST6NL
    ps = params.load_preset("rickshaw")
    vals = ps.nonlinear("vehicle", "bench_fmu")
    p = np.array([vals[n][0] for n in model.parameter_names])
    stock = fmpy.sundials.CVodeSolver.f
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        path = str(fmu.build(Path(tmp), ["twst6"])[0])
        print(f"twst6.fmu built in {time.perf_counter() - t0:.2f} s")
        for kmh in (20, 40):
            road = bump_under(model, p, "rear_left", ps.bump["height"], ps.bump["length"], kmh / 3.6)
            t0 = time.perf_counter()
            c = crossing.crossing(model, p, road)
            fig = crossing.figures(c)
            t_ref = time.perf_counter() - t0
            t_end = c.t[-1]
            ref_air = fig.airborne_s["rear_left"]
            print(f"\n{kmh} km/h: twst crossing: peak roll {fig.peak_roll_deg:.6f} deg, rear-left airborne "
                  f"{ref_air:.6f} s, {t_ref * 1e3:.0f} ms")
            tt = np.union1d(np.arange(0.0, t_end + 5e-5, 1e-4), [road.crossing_time])
            table = np.zeros(tt.size, dtype=[("time", float)] + [(n, float) for n in INPUTS])
            table["time"] = tt
            for i, n in enumerate(INPUTS):
                table[n] = road.heights(tt)[:, i]
            runs = [("ME, stock FMPy", "ModelExchange", 1e-3, stock),
                    ("ME, FMPy with the input workaround", "ModelExchange", 1e-3, inputs_in_rhs(stock)),
                    ("CS, 2 ms steps", "CoSimulation", 2e-3, stock),
                    ("CS, 1 ms steps", "CoSimulation", 1e-3, stock),
                    ("CS, 0.5 ms steps", "CoSimulation", 5e-4, stock)]
            print(f"  {'':36s} {'peak roll':>10s} {'airborne':>10s} {'time':>8s} {'/ crossing':>10s}")
            for label, kind, step, f in runs:
                fmpy.sundials.CVodeSolver.f = f
                t0 = time.perf_counter()
                r = simulate_fmu(path, fmi_type=kind, stop_time=t_end, input=table, relative_tolerance=1e-7,
                                 output_interval=step, output=["roll", "compression_rear_left"])
                wall = time.perf_counter() - t0
                fmpy.sundials.CVodeSolver.f = stock
                roll = np.degrees(peak(r["time"], r["roll"]))
                air = airborne(r["time"], r["compression_rear_left"])
                e_air = abs(air - ref_air) / ref_air if ref_air else abs(air)
                print(f"  {label:36s} {abs(roll - fig.peak_roll_deg) / fig.peak_roll_deg:10.1e} {e_air:10.1e} "
                      f"{wall * 1e3:6.0f} ms {wall / t_ref:9.1f}x")
            if not ref_air:
                print("  (no lift-off at this speed: the airborne column is the FMU's airborne time, in s)")


if __name__ == "__main__":
    main()
