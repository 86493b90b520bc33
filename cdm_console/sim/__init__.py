"""How time passes, one subpackage per robot (plant, tick, view, metrics); plus the shared runner, recorder, loads."""
