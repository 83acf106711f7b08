# generated — do not edit. Written by `make derive` (python -m derive generate); source hash e31bd9ac6ad4231c.
"""Generated data of twst, installed as twst._generated."""
