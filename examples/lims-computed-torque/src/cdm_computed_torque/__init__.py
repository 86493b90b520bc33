"""Example cdm-console plug-in: a computed-torque controller for the LIMS elbow."""
