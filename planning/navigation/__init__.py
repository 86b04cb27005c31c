"""Walking commands from a planned or reactive law (guidance) and the closed-loop run scenes
that tie an image, its ground truth and a law together."""
