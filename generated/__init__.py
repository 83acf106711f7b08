# generated — do not edit. Written by `make derive` (python -m derive generate); source hash 576f38c2d5a4a2f1.
"""Generated data of twst, installed as twst._generated."""
