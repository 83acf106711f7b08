# generated — do not edit. Written by `make derive` (python -m derive generate); source hash f2e48d577ea2bc8c.
"""Generated data of twst, installed as twst._generated."""
