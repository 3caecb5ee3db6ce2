"""SSP 1.0 parameter values files (.ssv): occupant parameter sets for the plant FMU.

An .ssv (SSP 1.0, ``SystemStructureParameterValues``) is one ``ssv:ParameterSet`` (attributes
``version="1.0"`` and ``name``) holding ``ssv:Parameters/ssv:Parameter name=...`` elements, each
with one typed value, here ``ssv:Real value=... unit=...``, and an ``ssv:Units`` block that
declares every unit used as an ``ssc:Unit`` with its SI ``ssc:BaseUnit`` exponents.

* `write_ssv(path, values, name)` writes one (the plant's parameters by FMU variable name, with
  the FMU's units) and checks it with `validate_ssv` before it is replaced into place;
* `read_ssv(path)` returns ``{name: value}``: the start values for fmpy
  (``simulate_fmu(fmu, start_values=read_ssv(path))``), for `seatvib.cosim` instances, for
  every ``seatvib`` command (``--params FILE.ssv``) and for ``python -m seatvib.ssp --params``;
* `validate_ssv(path)` checks a file against the SSP 1.0 schema that fmpy ships
  (``fmpy/ssp/schema/SystemStructureParameterValues.xsd``), then the rules the schema cannot
  express: the namespace, unique parameter names, finite Real values and that every unit a
  parameter names is declared in ``ssv:Units``.

seatvib/data/presets/ (``seatvib.resources.presets()``; a checkout's presets/ links there) holds two: ``spec-default.ssv`` (the FMU's own start values, docs/model.md section 4) and
``iso5982-mean.ssv`` (calibrated by ``seatvib fit`` against ISO 5982 and Fairley & Griffin).
"""

from __future__ import annotations

import math
from pathlib import Path
from xml.sax.saxutils import quoteattr

SSV_NS = "http://ssp-standard.org/SSP1/SystemStructureParameterValues"
SSC_NS = "http://ssp-standard.org/SSP1/SystemStructureCommon"
NS = {"ssv": SSV_NS, "ssc": SSC_NS}

from .resources import PRESETS  # noqa: E402,F401 - the packaged presets (seatvib/data/presets)

# SI base-unit exponents (SSP ssc:BaseUnit attributes) of the plant's parameter units
UNIT_EXPONENTS = {
    "kg": {"kg": 1}, "kg.m2": {"kg": 1, "m": 2}, "m": {"m": 1}, "m/s2": {"m": 1, "s": -2},
    "N/m": {"kg": 1, "s": -2}, "N.s/m": {"kg": 1, "s": -1},
    "N.m/rad": {"kg": 1, "m": 2, "s": -2, "rad": -1},
    "N.m.s/rad": {"kg": 1, "m": 2, "s": -1, "rad": -1},
}


class SsvError(ValueError):
    """An .ssv file that is not a valid SSP 1.0 parameter set (or not one seatvib can use)."""


def plant_units() -> dict[str, str | None]:
    """Unit of each plant parameter (None for the dimensionless viscera axis), from the plant's
    table in seatvib.frequency's independent model (the same names and units as the FMU)."""
    from .fit import PARAMETER_UNITS

    return dict(PARAMETER_UNITS)


def write_ssv(path, values: dict, name: str, description: str = "",
              units: dict | None = None) -> Path:
    """Writes the parameter set `values` ({FMU variable name: float}) as an SSP 1.0 .ssv named
    `name`. `units` ({name: unit or None}, default the plant's) gives each Real its unit; the
    file is validated (`validate_ssv`) before it replaces `path`. Returns the path."""
    units = plant_units() if units is None else units
    path = Path(path)
    used = []
    rows = []
    for key, value in values.items():
        v = float(value)
        if not math.isfinite(v):
            raise SsvError(f"{key} = {value}: not a finite number")
        unit = units.get(key)
        attr = ""
        if unit:
            if unit not in UNIT_EXPONENTS:
                raise SsvError(f"{key}: unit {unit!r} has no SI base-unit definition here")
            attr = f" unit={quoteattr(unit)}"
            if unit not in used:
                used.append(unit)
        rows.append(f"    <ssv:Parameter name={quoteattr(key)}><ssv:Real value=\"{v!r}\"{attr}/>"
                    "</ssv:Parameter>")
    unit_rows = []
    for u in used:
        exps = " ".join(f'{k}="{e}"' for k, e in UNIT_EXPONENTS[u].items())
        unit_rows.append(f"    <ssc:Unit name={quoteattr(u)}><ssc:BaseUnit {exps}/></ssc:Unit>")
    desc = f" description={quoteattr(description)}" if description else ""
    text = "\n".join([
        '<?xml version="1.0" encoding="UTF-8"?>',
        f'<ssv:ParameterSet xmlns:ssv="{SSV_NS}" xmlns:ssc="{SSC_NS}" version="1.0" '
        f"name={quoteattr(name)}{desc}>",
        "  <ssv:Parameters>",
        *rows,
        "  </ssv:Parameters>",
        *(["  <ssv:Units>", *unit_rows, "  </ssv:Units>"] if unit_rows else []),
        "</ssv:ParameterSet>",
        "",
    ])
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(text, encoding="utf-8")
    try:
        validate_ssv(tmp)
    except Exception:
        tmp.unlink()
        raise
    tmp.replace(path)
    return path


def _schema():
    """The SSP 1.0 SystemStructureParameterValues schema that fmpy ships (lxml XMLSchema)."""
    import fmpy.ssp
    from lxml import etree

    xsd = Path(fmpy.ssp.__file__).parent / "schema" / "SystemStructureParameterValues.xsd"
    return etree.XMLSchema(etree.parse(str(xsd)))


def validate_ssv(path) -> None:
    """Raises SsvError unless `path` is a valid SSP 1.0 parameter values document (XSD) whose
    Real parameters are finite, uniquely named and use declared units."""
    from lxml import etree

    try:
        doc = etree.parse(str(path))
    except (OSError, etree.XMLSyntaxError) as e:
        raise SsvError(f"{path}: not readable XML: {e}") from e
    root = doc.getroot()
    if root.tag != f"{{{SSV_NS}}}ParameterSet":
        raise SsvError(f"{path}: the root element is {root.tag}, not ssv:ParameterSet "
                       f"in namespace {SSV_NS}")
    schema = _schema()
    if not schema.validate(doc):
        raise SsvError(f"{path}: not valid against the SSP 1.0 schema: {schema.error_log.last_error}")
    declared = {u.get("name") for u in root.iterfind("ssv:Units/ssc:Unit", NS)}
    seen = set()
    for p in root.iterfind("ssv:Parameters/ssv:Parameter", NS):
        name = p.get("name")
        if name in seen:
            raise SsvError(f"{path}: parameter {name} appears twice")
        seen.add(name)
        real = p.find("ssv:Real", NS)
        if real is None:
            continue
        if not math.isfinite(float(real.get("value"))):
            raise SsvError(f"{path}: parameter {name} = {real.get('value')} is not finite")
        unit = real.get("unit")
        if unit and unit not in declared:
            raise SsvError(f"{path}: parameter {name} uses unit {unit!r}, not declared in ssv:Units")


def read_ssv(path) -> dict[str, float]:
    """{parameter name: value} of an .ssv (validated first; Real values only, which is what the
    plant has). Use as fmpy start values: ``simulate_fmu(fmu, start_values=read_ssv(path))``."""
    from lxml import etree

    validate_ssv(path)
    root = etree.parse(str(path)).getroot()
    out = {}
    for p in root.iterfind("ssv:Parameters/ssv:Parameter", NS):
        real = p.find("ssv:Real", NS)
        if real is None:
            kind = etree.QName(p[0]).localname if len(p) else "nothing"
            raise SsvError(f"{path}: parameter {p.get('name')} is a {kind}, the plant's are Real")
        out[p.get("name")] = float(real.get("value"))
    return out


def plant_params(path, allowed=None) -> dict[str, float]:
    """`read_ssv`, refusing names the plant does not have (`allowed`: default its 26 model
    parameters and the two head-point offsets), so a typo cannot pass silently."""
    from .interface import HEAD_POINT_PARAMETERS, PARAMETERS

    values = read_ssv(path)
    allowed = set(PARAMETERS) | set(HEAD_POINT_PARAMETERS) if allowed is None else set(allowed)
    unknown = sorted(set(values) - allowed)
    if unknown:
        raise SsvError(f"{path}: the plant has no parameters {unknown}")
    return values


def controller_params(values: dict) -> dict[str, float]:
    """The part of a plant parameter set the controller designs on (its copy of the 26 model
    parameters; the head point changes no dynamics)."""
    from .interface import PARAMETERS

    return {k: v for k, v in values.items() if k in PARAMETERS}
