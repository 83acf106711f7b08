# generated — do not edit. Written by `make derive` (python -m derive generate); source hash 554dd01e12a4a259.
"""Generated data of twst, installed as twst._generated."""
