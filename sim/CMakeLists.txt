# Plant simulator: pure core + DDS node (issue: plant simulator). Nothing here yet.
