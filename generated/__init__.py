# generated — do not edit. Written by `make derive` (python -m derive generate); source hash 791f3dfb07689a5e.
"""Generated data of twst, installed as twst._generated."""
