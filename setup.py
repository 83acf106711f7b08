"""Only what pyproject.toml cannot say: the compiled C, built by cffi (API mode)
from generated/c into the extension module twst._twst_c."""
from setuptools import setup

setup(cffi_modules=["twst/_build_ffi.py:ffibuilder"])
