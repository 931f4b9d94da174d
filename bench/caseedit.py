"""Helpers the bench scripts share (bench/stress/run-stress.py, bench/accuracy/run-accuracy.py,
bench/lts-stability-sweep.py): editing a case XML and reading a run's CSV output."""
import csv
import os
import xml.etree.ElementTree as ET


def set_param(root, key, value):
    """Sets <execution><parameters><parameter key=KEY value=VALUE>, adding it when absent."""
    params = root.find("execution/parameters")
    for p in params.findall("parameter"):
        if p.get("key") == key:
            p.set("value", str(value))
            return
    ET.SubElement(params, "parameter", {"key": key, "value": str(value)})


def set_probes(root, interval, items):
    """Replaces <execution><special><probes> by one of the interval with items [(tag, attrs)], e.g.
    ("point", {"name": "wall", "x": 0.99, "y": 0.0, "z": 0.03}) or a "line"; numbers as repr."""
    ex = root.find("execution")
    special = ex.find("special")
    if special is None:
        special = ET.Element("special")
        ex.insert(0, special)
    for old in special.findall("probes"):
        special.remove(old)
    pr = ET.SubElement(special, "probes", {"interval": repr(interval)})
    for tag, attrs in items:
        ET.SubElement(pr, tag, {k: (v if isinstance(v, str) else repr(v)) for k, v in attrs.items()})


def read_rows(path):
    """A CSV's rows as dicts; none when the file does not exist."""
    if not os.path.exists(path):
        return []
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def front_series(out):
    """(time, largest xmax over the subdomains) from a run's diagnostics.csv, sorted by time (one row
    per subdomain and time; a subdomain without fluid has an empty xmax)."""
    fronts = {}
    for r in read_rows(os.path.join(out, "diagnostics.csv")):
        if r["xmax"] == "":
            continue
        t = float(r["time"])
        fronts[t] = max(fronts.get(t, -1e30), float(r["xmax"]))
    return sorted(fronts.items())
