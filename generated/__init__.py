# generated — do not edit. Written by `make derive` (python -m derive generate); source hash bbedbe040b5defe6.
"""Generated data of twst, installed as twst._generated."""
