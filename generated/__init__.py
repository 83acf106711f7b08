# generated — do not edit. Written by `make derive` (python -m derive generate); source hash fbfda6a4526d979a.
"""Generated data of twst, installed as twst._generated."""
