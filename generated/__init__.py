# generated — do not edit. Written by `make derive` (python -m derive generate); source hash c33d804cff063303.
"""Generated data of twst, installed as twst._generated."""
