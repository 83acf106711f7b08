# generated — do not edit. Written by `make derive` (python -m derive generate); source hash c40893feea50f530.
"""Generated data of twst, installed as twst._generated."""
