"""Jinja2 templates of the reports, installed as the package ``calc.templates``."""
