"""The concurrent state estimator and the No-SE / Passive-SE / Active-SE variants."""
