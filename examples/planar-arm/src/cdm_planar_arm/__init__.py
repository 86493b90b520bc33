"""Example cdm-console plug-in: a 2-DOF planar arm driven by two antagonistic cable pairs."""
