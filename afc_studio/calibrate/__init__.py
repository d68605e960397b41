"""Fitting a project's unknown parameters to published or measured figures (no Qt)."""
