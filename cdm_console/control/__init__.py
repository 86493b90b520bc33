"""What each robot is TOLD, one subpackage per robot: its controllers; plus the shared differentiator, trajectories."""
