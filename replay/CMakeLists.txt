# Replay: a recorded mission on a timeline, through the mission's own reducer.
nadir_module(nadir_replay replay nadir_mission)
