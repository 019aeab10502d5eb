"""fbdcheck: check free-body diagrams and equations of motion of rigid bodies."""

__version__ = "0.1.0"
