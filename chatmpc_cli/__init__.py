"""ChatMPC: natural-language personalization of an MPC-CBF controller."""

__version__ = "0.1.0"
