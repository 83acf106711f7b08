"""twst: vibration and stability of the three-wheeled scooter taxi.

The runtime evaluates compiled code generated from the symbolic derivation
(``derive/``, build time only); it never imports SymPy.

    >>> from twst import TWST2
    >>> TWST2.ratios([219.7, 10.3, 68600, 250490, 2207.5], 15.95)   # mu, tau, eta
"""
from .compiled import MODELS, TWST2, TWST6, CompiledModel, TwstError

__all__ = ["MODELS", "TWST2", "TWST6", "CompiledModel", "TwstError", "casadi_function"]
__version__ = "0.1.0"


def casadi_function(name: str):
    """Load a generated CasADi function (e.g. "twst6_frf") with casadi.Function.load."""
    from importlib import resources

    import casadi  # optional dependency: pip install twst[casadi]

    path = resources.files("twst._generated").joinpath("casadi", f"{name}.casadi")
    if not path.is_file():
        raise KeyError(f"no generated CasADi function {name!r}")
    return casadi.Function.load(str(path))
