"""What each robot IS, one subpackage per robot: its robot file, Pinocchio dynamics, cables, drives and sensors."""
