"""Thesis chapter 4's measurement apparatus.

Navigation score, optimal distance, test paths, evaluation runs (through the navigation
stack), their tables and trajectory figures.
"""

__all__: list[str] = []
