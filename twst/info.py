"""The model descriptions written by ``make derive`` (generated/model_info.json),
so that the runtime never hard-codes a parameter, coordinate or output name."""
import json
from functools import lru_cache
from importlib import resources


@lru_cache(maxsize=None)
def model_info() -> dict:
    return json.loads(resources.files("twst._generated").joinpath("model_info.json").read_text(encoding="utf-8"))


def model(name: str) -> dict:
    models = model_info()["models"]
    if name not in models:
        raise KeyError(f"unknown model {name!r}; known: {', '.join(models)}")
    return models[name]


def parameter_names(name: str) -> list:
    return [p["name"] for p in model(name)["parameters"]]


@lru_cache(maxsize=None)
def verification() -> dict:
    return json.loads(resources.files("twst._generated").joinpath("verification.json").read_text(encoding="utf-8"))
