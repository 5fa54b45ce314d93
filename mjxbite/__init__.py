"""mjxbite: bite-transfer simulation with a soft-body head and an articulated jaw in MuJoCo."""

__version__ = "0.1.0"
