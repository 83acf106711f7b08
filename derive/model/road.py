"""The road input of the paper's section 2.2: a CROW speed bump (eq. 10), as data.

A one-period cosine bump of height H and length L, crossed at constant speed
v: under the tyre the road rises by  y(t) = H/2 * (1 - cos(2*pi*v*t/L))  for
0 <= t <= L/v and is flat elsewhere.  Its oscillating part has angular
frequency omega = 2*pi*v/L and amplitude H/2.
"""
import sympy as sp

H, L, v = sp.symbols("H L v", positive=True)
t = sp.Symbol("t", real=True)
distance = sp.Symbol("s", real=True)

PROFILE_OF_DISTANCE = H / 2 * (1 - sp.cos(2 * sp.pi * distance / L))
PROFILE_OF_TIME = PROFILE_OF_DISTANCE.subs(distance, v * t)
FREQUENCY = 2 * sp.pi * v / L  # omega of the profile in time
MEAN_HEIGHT = H / 2
AMPLITUDE = H / 2
