# generated — do not edit. Written by `make derive` (python -m derive generate); source hash 92626b36068b09f6.
"""Generated data of twst, installed as twst._generated."""
