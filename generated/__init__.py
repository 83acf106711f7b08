# generated — do not edit. Written by `make derive` (python -m derive generate); source hash 08b1fec6ceec0a89.
"""Generated data of twst, installed as twst._generated."""
