# The HTML/CSV report of a recorded mission, read through the replay timeline.
nadir_module(nadir_report report nadir_replay nadir_analysis nadir_image Threads::Threads)
