"""The motor files the datasheet tests use, and that they are what the tests assume."""

from __future__ import annotations

from pathlib import Path

from calc.motorfile import parse_motor

# A name and a description that would be markup, a script and a file request if any
# output took them for HTML.
HOSTILE_NAME = '<script>alert(1)</script><img src="file:///etc/passwd">'
HOSTILE = f"""\
name: '{HOSTILE_NAME}'
description: "</style><script>alert(2)</script> & <a href='http://example.com'>x</a>"
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction:
  dynamic: 0.16
  static: 0.176
"""

# A climbing motor: the two directions differ; requirements in both, actuator limits.
INCLINED = """\
name: Inclined prototype P-2
description: Rod at 30 deg, slider climbing in the positive direction.
rod_mass: 3 g
slider_mass: 2 g
stroke: 20 um
contact_force: 1.5 N
friction:
  dynamic: 0.2
  static: 0.24
orientation: 30 deg
drive:
  stick_slip_kappa: 0.8
  slip_slip_kappa: 3
actuator:
  max_frequency: 3 kHz
  max_acceleration: 500 m/s^2
requirements:
  min_velocity: 40 mm/s
  max_startup_time: 3 ms
  direction: both
"""

# Limits written to 8 digits, as a data sheet of an amplifier may give them: wider than
# the limit column of the checks table at the tables' size.
LONG_LIMITS = INCLINED.replace("max_frequency: 3 kHz", "max_frequency: 0.13297781 kHz").replace(
    "max_acceleration: 500 m/s^2", "max_acceleration: 9.4231027 g0"
)

# The widest numbers the tool computes: a0+ near its 1e12 m/s^2 and kappa at 1e12 give a
# rod acceleration of 24 whole digits; a stroke of 1 pm, a drive frequency of 18.
WIDEST = """\
name: Widest numbers
rod_mass: 1 ug
slider_mass: 1 ug
stroke: 1 pm
contact_force: 999.99 N
friction:
  dynamic: 0.01
  static: 1
drive:
  stick_slip_kappa: 1
  slip_slip_kappa: 1e12
actuator:
  max_frequency: 123456.78901 kHz
  max_acceleration: 0.000123456789 km/s^2
requirements:
  min_velocity: 0.00000123456789 km/s
  max_startup_time: 1.23456789e-7 ms
  min_smoothness: 1.5
"""


def motor_text(name: str, stroke: str = "25 um") -> str:
    """The paper's motor under another name (and stroke)."""
    return HOSTILE.replace(f"'{HOSTILE_NAME}'", f"'{name}'").replace("25 um", stroke)


def write(folder: Path, file: str, text: str) -> Path:
    path = folder / file
    path.write_text(text, encoding="utf-8")
    return path


def test_the_motors_are_what_the_tests_assume() -> None:
    hostile = parse_motor(HOSTILE)
    assert hostile.name == HOSTILE_NAME
    assert hostile.symmetric
    inclined = parse_motor(INCLINED)
    assert not inclined.symmetric
    assert inclined.requirements is not None
    assert inclined.requirements.direction == "both"
    assert parse_motor(motor_text("Other", "30 um")).stroke == 30e-6
    assert parse_motor(LONG_LIMITS).actuator is not None
    widest = parse_motor(WIDEST)
    assert widest.drive.slip_slip_kappa == 1e12
    assert widest.stroke == 1e-12
