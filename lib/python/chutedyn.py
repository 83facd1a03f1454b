"""chutedyn: a six-degree-of-freedom model of a deployed parachute.

The Python face of chutedyn's core and host tools (lib/docs/python.md):

    import chutedyn
    r = chutedyn.run("examples/cases/aeroconical-still-air.json")
    r["theta"]                      # numpy array, deg (MODEL.md section 7)
    case = chutedyn.Case("examples/cases/aeroconical-still-air.json")
    case["payload.mass"] = 120.0    # any case-file key; checked at once
    mc = chutedyn.montecarlo(case, runs=200)
    mc.metrics["landing_x_m"]

Everything runs in the compiled extension _chutedyn with the GIL
released. Errors are exceptions: CaseError (a ValueError) names the case
file and key or the option refused; StepError (a RuntimeError) gives the
time and status of the step that failed.
"""

import _chutedyn
from _chutedyn import Case, CaseError, StepError, Simulator

__version__ = _chutedyn.__version__
__all__ = ["Case", "CaseError", "StepError", "Simulator", "Run", "MonteCarlo",
           "Sensitivity", "run", "montecarlo", "sensitivity", "modes", "UNITS"]

# The units of the CSV's columns (MODEL.md section 7); a_<name> columns
# (control positions) are dimensionless, in [-1, 1].
UNITS = {
    "t": "s", "x1": "m", "y1": "m", "z1": "m",
    "u": "m/s", "v": "m/s", "w": "m/s",
    "p": "deg/s", "q": "deg/s", "r": "deg/s",
    "theta": "deg", "phi": "deg", "psi": "deg", "attitude": "deg",
    "alpha_c": "deg", "airspeed_c": "m/s",
}


class Run:
    """A flown case: the CSV's columns, by name, as numpy arrays.

    data is the whole table (rows by columns, one row per output
    interval); r[name] is a view of one column of it, not a copy.
    """

    def __init__(self, columns, data, steps, rejected, table_range_left, wind_flags):
        self.columns = list(columns)
        self.data = data
        self.steps = steps                # accepted steps
        self.rejected = rejected          # rejected steps (adaptive runs)
        self.table_range_left = table_range_left  # alpha left the table somewhere
        self.wind_flags = wind_flags      # the wind source's flag bits seen
        self._index = {name: i for i, name in enumerate(self.columns)}

    def __getitem__(self, name):
        try:
            return self.data[:, self._index[name]]
        except KeyError:
            raise KeyError(f"{name!r}: not a column (columns: {', '.join(self.columns)})") from None

    def __contains__(self, name):
        return name in self._index

    def __len__(self):
        return self.data.shape[0]

    def keys(self):
        return list(self.columns)

    def units(self, name):
        """The unit of a column ("1" for an actuator position)."""
        if name not in self._index:
            raise KeyError(f"{name!r}: not a column")
        return UNITS.get(name, "1")

    def __repr__(self):
        return f"<chutedyn.Run {len(self)} rows x {len(self.columns)} columns>"


def run(case, scalar="double", step=None, adaptive=None):
    """Flies a case (a Case or a case file's path) as `chutedyn run` does.

    scalar: "double" or "float"; step: the integration step in s (None:
    the case's); adaptive: a tolerance for the variable-step mode (None:
    fixed steps). Returns a Run whose columns equal the CLI's CSV.
    """
    return Run(*_chutedyn.run(case, scalar, step, adaptive))


class MonteCarlo:
    """A Monte Carlo campaign (lib/docs/dispersion.md), run by run.

    inputs: runs x len(input_names) array of each run's drawn inputs;
    metrics: dict of arrays, one value per run (descent_rate_m_s,
    amplitude_deg, period_s, landing_x_m, landing_y_m, drift_m, landed);
    ok: which runs succeeded (errors: the message of those that did not);
    footprint: mean point, CEP50, CEP95 and covariance of the landings.
    Guided campaigns add unguided (metrics of the same drops with the
    commands neutral), unguided_footprint and target.
    """

    def __init__(self, d):
        self.__dict__.update(d)

    def __len__(self):
        return len(self.ok)

    def __repr__(self):
        return f"<chutedyn.MonteCarlo {len(self)} runs, {int(self.ok.sum())} ok>"


def montecarlo(case, runs=1000, seed=1, sigma=0.05, sigma_theta_deg=5.0,
               sigma_wind_direction_deg=10.0, threads=0, duration=None):
    """The campaign `chutedyn montecarlo` flies, with the same options.

    Run i's inputs come from (seed, i) alone: the arrays are the same on
    any number of threads (0: every hardware thread).
    """
    return MonteCarlo(_chutedyn.montecarlo(case, runs, seed, sigma, sigma_theta_deg,
                                           sigma_wind_direction_deg, threads, duration))


class Sensitivity:
    """Each input moved by -fraction and +fraction of its value.

    input_names, base_values, minus_values, plus_values, varied: one
    entry per input; base: the metrics of the case as it is (arrays of
    one); low, high: dicts of metric arrays, one value per input.
    """

    def __init__(self, d):
        self.__dict__.update(d)

    def __len__(self):
        return len(self.input_names)

    def __repr__(self):
        return f"<chutedyn.Sensitivity {len(self)} inputs, fraction {self.fraction}>"


def sensitivity(case, fraction=0.05):
    """The table of `chutedyn sensitivity` as arrays."""
    return Sensitivity(_chutedyn.sensitivity(case, fraction))


def modes(case):
    """The trims of the case's canopy in still air and their modes.

    A list of dicts, one per trim (vertical first): theta_deg,
    descent_rate_m_s, horizontal_speed_m_s, glide_angle_deg, alpha_c_deg,
    state (SI, rad; state order u v w p q r theta phi psi x1 y1 z1), and
    per mode: eigenvalues (complex, 1/s), period_s, damping_ratio,
    amplitude_time_s, dominant_state.
    """
    return _chutedyn.modes(case)
