"""What the LIMS elbow (paper 000) is: description, rolling-elbow dynamics, cables, drive and sensors."""
