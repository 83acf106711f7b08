# generated — do not edit. Written by `make derive` (python -m derive generate); source hash 8774b44b45e60368.
"""Generated data of twst, installed as twst._generated."""
