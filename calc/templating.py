"""The Jinja2 environment of every report: templates from ``templates/`` (installed as
``calc.templates``), autoescaping for HTML, undefined names as errors, and the one
number-formatting filter.
"""

from __future__ import annotations

import functools
import re
from importlib import resources
from typing import TYPE_CHECKING, Any

from calc.modes import kappa_text, whole_digits

if TYPE_CHECKING:
    import jinja2


def significant(value: float, digits: int = 6, trim: bool = False) -> str:
    """A number to ``digits`` significant digits, trailing zeros kept: 52.5000, 1333.57;
    with ``trim``, trailing zeros dropped as by ``:g`` (0.5, 4.9). A number with more
    whole digits than that is written in full, as the sentences write it
    (:func:`calc.modes.in_full`): 1244928, not 1.24493e+06.

    Examples
    --------
    >>> significant(52.5), significant(1333.5673), significant(0.5, 3), significant(4.9, trim=True)
    ('52.5000', '1333.57', '0.500', '4.9')
    >>> significant(1244928.3), significant(-2.5e7, trim=True), significant(4e-5)
    ('1244928', '-25000000', '4.00000e-05')
    >>> significant(1.2345678e22)
    '12345678000000000000000'
    """
    text = f"{value:.{digits}g}" if trim else f"{value:#.{digits}g}".rstrip(".")
    return whole_digits(value) if "e+" in text else text


@functools.cache
def environment() -> jinja2.Environment:
    """The shared template environment."""
    import jinja2

    folder = resources.files("calc.templates")
    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(str(folder)),
        autoescape=jinja2.select_autoescape(["html", "html.j2", "svg", "xml"]),
        undefined=jinja2.StrictUndefined,
        keep_trailing_newline=True,
        trim_blocks=True,
        lstrip_blocks=True,
    )
    env.filters["sig"] = significant
    env.filters["kappa"] = kappa_text
    env.filters["md"] = markdown_text
    return env


_MARKDOWN_SPECIAL = re.compile(r"([\\`*_{}\[\]<>()#+!|~&$])")  # $: GitHub's math


def markdown_text(text: str) -> str:
    r"""``text`` as literal Markdown: its punctuation that Markdown reads (emphasis, code,
    links, HTML, table cells, GitHub's $math$) backslash-escaped, as CommonMark allows
    for any.

    >>> print(markdown_text("**Bold** <b>x</b> | y"))
    \*\*Bold\*\* \<b\>x\</b\> \| y
    """
    return _MARKDOWN_SPECIAL.sub(r"\\\1", text)


def render(template: str, **context: Any) -> str:
    """Render ``templates/<template>`` with ``context``."""
    return environment().get_template(template).render(**context)
