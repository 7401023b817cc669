"""`inertia size`: from targets to the drive or the motor (calc.design)."""

from __future__ import annotations

from enum import StrEnum
from pathlib import Path

import typer

from calc.cli.app import app, choice, emit, print_json
from calc.cli.query import (
    CriterionChoice,
    CriterionOption,
    DirectionChoice,
    DirectionOption,
    MotorArgument,
    Q,
    SlipKappa,
    StickKappa,
    number_within,
    quantity_option,
)
from calc.errors import InputError


class VaryChoice(StrEnum):
    kappa = "kappa"
    stroke = "stroke"
    contact_force = "contact_force"
    slider_mass = "slider_mass"


class ModeChoice(StrEnum):
    all = "all"
    discrete_stick_slip = "discrete-stick-slip"
    continuous_stick_slip = "continuous-stick-slip"
    discrete_slip_slip = "discrete-slip-slip"
    continuous_slip_slip = "continuous-slip-slip"


class SizeFormat(StrEnum):
    table = "table"
    json = "json"


SIZE_EPILOG = """Examples:

  inertia size motors/hunstig2013.yaml --target-velocity 50mm/s

  inertia size motors/hunstig2013.yaml --target-velocity 100mm/s \\
    --max-startup-time 2ms

  inertia size motors/hunstig2013.yaml --target-velocity 50mm/s \\
    --vary stroke --format json

For each mode: the least demanding value of the varied parameter that meets every target \
-- the smallest kappa (drive acceleration), stroke or contact force, or the heaviest \
slider -- and the motor's indicators there, or a plain statement why no value can. \
kappa is sized within each mode's range (stick-slip 0 < kappa <= 1, slip-slip \
kappa > 1); the other parameters at the file's kappas (or --stick-kappa, --slip-kappa, \
each for the modes of its family). \
Targets met over a whole range say so; an answer at an open end (just above kappa = 1) \
is shown as '> 1'. A least demanding value a motor file does not take (kappa <= 1e-12, \
a stroke below 1 pm, mu_d F_c / m_S below 1e-6 m/s^2, a slider over 1000 kg) gives way to \
the end of what it takes. Values are printed rounded towards where they hold, so that \
one copied into the motor file passes 'inertia check'. With an actuator section: the \
fastest point within its limits and whether the targets fit under them. Quantities take \
units as in motor files ('50 mm/s', '2 ms'); JSON is in SI units."""


TargetVelocity = typer.Option(
    ...,
    "--target-velocity",
    metavar="V",
    help="Least steady-state velocity v̄∞, e.g. '50 mm/s'.",
    show_default=False,
)
MaxStartupTime = typer.Option(
    None,
    "--max-startup-time",
    metavar="T",
    help="Longest start-up time T·p_q, e.g. '2 ms'.",
    show_default=False,
)


def _smoothness_broken(smoothness: float) -> str | None:
    from calc.design import target_broken

    return target_broken(smoothness)


MinSmoothness = typer.Option(
    None,
    "--min-smoothness",
    parser=number_within(_smoothness_broken, "1.5"),
    metavar="S",
    help="Least smoothness ς∞, a plain number.",
    show_default=False,
)
VaryOption = choice(VaryChoice.kappa, "--vary", help="The parameter to size.")
ModeOption = choice(  # the choices in the help, as simulate's --mode
    ModeChoice.all,
    "--mode",
    help="The mode to size, or all four: " + " | ".join(ModeChoice),
    metavar="MODE",
)
SizeFormatOption = choice(SizeFormat.table, "--format", help="Output format.")


@app.command(
    help="Size the drive or the motor for targets: the least demanding value in each mode.",
    epilog=SIZE_EPILOG,
)
def size(
    motor: Path = MotorArgument,
    target_velocity: str = TargetVelocity,
    max_startup_time: str | None = MaxStartupTime,
    min_smoothness: float | None = MinSmoothness,
    vary: VaryChoice = VaryOption,
    mode: ModeChoice = ModeOption,
    direction: DirectionChoice = DirectionOption,
    q: float = Q,
    startup_criterion: CriterionChoice = CriterionOption,
    stick_kappa: float | None = StickKappa,
    slip_kappa: float | None = SlipKappa,
    output_format: SizeFormat = SizeFormatOption,
) -> None:
    from calc.design import MODES, Targets, check_targets, check_vary, render_table
    from calc.design import size as run_size
    from calc.evaluation import check_kappa, check_q
    from calc.modes import Mode
    from calc.motorfile import load_motor

    velocity = quantity_option(target_velocity, "velocity", "--target-velocity")
    assert velocity is not None
    startup = quantity_option(max_startup_time, "time", "--max-startup-time")
    if min_smoothness is not None and (rule := _smoothness_broken(min_smoothness)) is not None:
        raise InputError.single(
            f"{min_smoothness:g} is out of range: {rule}", field="--min-smoothness"
        )
    check_q(q, "--q")
    for kappa, option, family, other in (
        (stick_kappa, "--stick-kappa", Mode.DISCRETE_STICK_SLIP, "--slip-kappa"),
        (slip_kappa, "--slip-kappa", Mode.DISCRETE_SLIP_SLIP, "--stick-kappa"),
    ):
        if kappa is None:
            continue
        if vary is VaryChoice.kappa:
            raise InputError.single(
                "has no effect with --vary kappa, which sizes kappa itself; use it with "
                "--vary stroke, contact_force or slider_mass",
                field=option,
            )
        if mode is not ModeChoice.all and Mode(mode.value).slip_slip != family.slip_slip:
            raise InputError.single(  # the one mode sized is of the other family
                f"has no effect with --mode {mode.value}, which runs at {other}; leave it "
                f"out, or give {other}",
                field=option,
            )
        check_kappa(family, kappa, option)
    loaded = load_motor(motor)
    check_vary(loaded, vary.value, "--vary")
    targets = Targets(velocity, startup, min_smoothness)
    check_targets(targets, {"velocity": "--target-velocity", "startup_time": "--max-startup-time",
                            "smoothness": "--min-smoothness"})  # fmt: skip
    result = run_size(
        loaded,
        targets,
        vary=vary.value,
        modes=MODES if mode is ModeChoice.all else (Mode(mode.value),),
        direction=direction.value,
        q=q,
        startup_criterion=startup_criterion.value,
        stick_slip_kappa=stick_kappa,
        slip_slip_kappa=slip_kappa,
    )
    if output_format is SizeFormat.json:
        print_json(result.to_dict())
    else:
        emit(render_table(result))
