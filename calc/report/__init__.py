"""Datasheets of inertia motors: one HTML and one PDF per motor, alone or in batch.

- :mod:`calc.report.context`: the frozen :class:`~calc.report.context.Datasheet` the
  templates read, built from the evaluation, the kappa sweep, the requirements check and
  the trajectories of a motor.
- :mod:`calc.report.plots`: figures 6-12 of the paper for the motor, as SVG.
- :mod:`calc.report.render`: HTML from templates/ (Jinja2), PDF with WeasyPrint.
- :mod:`calc.report.batch`: many motor files in parallel, with an index.

matplotlib, Jinja2 and WeasyPrint are imported only when a datasheet is made.
"""
