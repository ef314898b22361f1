"""What a run measures and what theory predicts: measures, extraction from runs, predictability, the continuum models."""
