"""Reading one VTK frame of a drum run (output.vtk = true; src/output/vtk_writer.cpp)."""
import re
import xml.etree.ElementTree as ET


def arrays(path):
    """The frame's named DataArrays as lists of floats."""
    out = {}
    for a in ET.parse(path).getroot().iter("DataArray"):
        if a.get("Name"):
            out[a.get("Name")] = [float(x) for x in re.split(r"\s+", (a.text or "").strip()) if x]
    return out
