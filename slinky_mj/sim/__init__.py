"""Running a model: protocols and the run loop (simulate), observation, recording, energy, the dm_env task, batches."""
