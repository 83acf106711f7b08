"""Vehicle models as data.  ``MODELS`` lists every model the pipeline derives."""
from . import twst2, twst6

MODELS = {m.name: m for m in (twst6.MODEL, twst2.MODEL)}

for _m in MODELS.values():
    _m.validate()
