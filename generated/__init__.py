# generated — do not edit. Written by `make derive` (python -m derive generate); source hash bef04201874c78fd.
"""Generated data of twst, installed as twst._generated."""
