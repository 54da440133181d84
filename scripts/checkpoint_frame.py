"""Reading the discs of a drum run's checkpoint.bin (docs/checkpoint.md "Format"): the resolved
scene and, for every disc, its centre, velocity, species and radius, at the checkpoint's time.
Read-only and checked like drumdem's own reader where it matters here (magic, version, byte
order, length, FNV-1a checksum); a damaged file is refused, never half-read."""
import lzma
import math
import struct
import tomllib

MAGIC = b"DRUMDEMCKPT"
VERSIONS = range(2, 7)  # the format versions drumdem reads (src/drum/checkpoint.hpp)
SECTIONS = ("SCEN", "RUN_", "SYST", "NBRS", "INTG")


def fnv1a64(data):
    h = 14695981039346656037
    for b in data:
        h = ((h ^ b) * 1099511628211) & 0xFFFFFFFFFFFFFFFF
    return h


class _Reader:
    def __init__(self, data, where):
        self.data, self.pos, self.where = data, 0, where

    def take(self, fmt):
        size = struct.calcsize(fmt)
        if self.pos + size > len(self.data):
            raise ValueError(f"{self.where}: ends early ({size} bytes needed, {len(self.data) - self.pos} left)")
        out = struct.unpack_from(fmt, self.data, self.pos)
        self.pos += size
        return out

    def u64(self):
        return self.take("<Q")[0]

    def array(self, code):
        n = self.u64()
        return list(self.take(f"<{n}{code}")) if n else []

    def string(self):
        n = self.u64()
        return bytes(self.take(f"<{n}s")[0]).decode()


def read(path):
    """checkpoint.bin (or checkpoint.bin.xz): {"scene": dict, "t_s", "x", "y", "vx", "vy", "species", "radius"} (SI units)."""
    # a parked or committed checkpoint is xz-compressed (scripts/park_runs.sh)
    data = lzma.open(path).read() if str(path).endswith(".xz") else open(path, "rb").read()
    if not data.startswith(MAGIC):
        raise ValueError(f"{path}: not a drumdem checkpoint (it does not begin with {MAGIC.decode()!r})")
    head = _Reader(data[len(MAGIC):], path)
    version, bom, total = head.take("<IIQ")
    if version not in VERSIONS:
        raise ValueError(f"{path}: format version {version}; readable: {VERSIONS.start} to {VERSIONS.stop - 1}")
    if bom != 0x01020304:
        raise ValueError(f"{path}: byte-order mark {bom:#010x}; readable: 0x01020304 (little-endian)")
    if total != len(data):
        raise ValueError(f"{path}: truncated or padded: {len(data)} bytes of the {total} its header records")
    stored = struct.unpack_from("<Q", data, len(data) - 8)[0]
    if stored != fnv1a64(data[:-8]):
        raise ValueError(f"{path}: checksum mismatch: the file is corrupt")
    body, sections = _Reader(data[len(MAGIC) + 16:-8], path), {}
    while body.pos < len(body.data):
        tag = bytes(body.take("<4s")[0]).decode(errors="replace")
        n = body.u64()
        if tag not in SECTIONS or tag in sections:
            raise ValueError(f"{path}: section {tag!r} unknown or repeated; allowed: {', '.join(SECTIONS)} once each")
        if body.pos + n > len(body.data):
            raise ValueError(f"{path}: section {tag} runs past the end ({n} bytes, {len(body.data) - body.pos} left)")
        sections[tag] = body.data[body.pos:body.pos + n]
        body.pos += n
    missing = [t for t in SECTIONS if t not in sections]
    if missing:
        raise ValueError(f"{path}: section(s) {', '.join(missing)} missing")
    scene = tomllib.loads(_Reader(sections["SCEN"], f"{path} SCEN").string())
    s = _Reader(sections["SYST"], f"{path} SYST")
    n, pairs = s.u64(), s.u64()
    buf = s.array("d")
    if len(buf) != 5 * n + pairs:
        raise ValueError(f"{path}: SYST holds {len(buf)} state values; {n} discs and {pairs} pairs need {5 * n + pairs}")
    for what, code in (("pair i", "I"), ("pair j", "I"), ("k_t", "d"), ("impact speed", "d"), ("touching", "B")):
        if len(s.array(code)) != pairs:
            raise ValueError(f"{path}: SYST's {what} array is not of the {pairs} pairs")
    s.take("<6dB")  # energy ledger, started
    # the last commit's contacts and max overlap, t, steps, evaluations, epoch
    _contacts, _overlap, t_s, _steps, _evals, _epoch = s.take("<QddQQQ")
    drums = s.u64()
    s.take(f"<{3 * drums}d")
    species = s.array("I")
    radius_of = [sp["radius_m"] for sp in scene["species"]]
    if len(species) != n or any(k >= len(radius_of) for k in species):
        raise ValueError(f"{path}: SYST's species of the {n} discs are not {n} indices below {len(radius_of)}")
    return {"scene": scene, "t_s": t_s, "x": buf[:n], "y": buf[n:2 * n], "vx": buf[2 * n:3 * n],
            "vy": buf[3 * n:4 * n], "species": species, "radius": [radius_of[k] for k in species]}


def distances_from_wall(frame):
    """Each disc centre's distance from the drum's wall, R - |r| (the drum's centre is the origin;
    h_p of src/drum/observables.cpp is a species' mean of these)."""
    radius = frame["scene"]["drum"]["diameter_m"] / 2
    return [radius - math.hypot(x, y) for x, y in zip(frame["x"], frame["y"])]


def check_against_timeseries(checkpoint, timeseries):
    """The checkpoint's per-species count and mean h against the last row of the run's
    timeseries.csv (the same instant for a finished run whose end is a sample): a reader that
    went astray in the format gives other numbers. Returns the mismatches."""
    import csv
    f = read(checkpoint)
    rows = list(csv.DictReader(open(timeseries)))
    if not rows:
        return [f"{timeseries} has no samples"]
    last, wall_h = rows[-1], distances_from_wall(f)
    if abs(float(last["t_s"]) - f["t_s"]) > 1e-6 * max(1.0, f["t_s"]):
        return [f"the last sample is at t = {last['t_s']} s, the checkpoint at {f['t_s']!r} s"]
    bad = []
    for k, sp in enumerate(f["scene"]["species"]):
        hs = [z for z, s in zip(wall_h, f["species"]) if s == k]
        if not hs:
            bad.append(f"species {sp['name']}: no discs in the checkpoint")
            continue
        count, h = int(last[f"count_{sp['name']}"]), float(last[f"h_{sp['name']}_m"])
        if len(hs) != count or not math.isclose(sum(hs) / len(hs), h, rel_tol=1e-9):
            bad.append(f"species {sp['name']}: {len(hs)} discs, mean h {sum(hs) / len(hs)!r} m; "
                       f"timeseries.csv: {count}, {h!r} m")
    return bad


if __name__ == "__main__":
    import sys
    args = sys.argv[1:]
    if len(args) == 1:
        args = [f"{args[0]}/checkpoint.bin", f"{args[0]}/timeseries.csv"]
    if len(args) != 2:
        sys.exit("usage: checkpoint_frame.py RUN | CHECKPOINT TIMESERIES   (the checkpoint's discs against the last sample)")
    try:
        problems = check_against_timeseries(*args)
    except (OSError, ValueError, KeyError, IndexError, lzma.LZMAError, tomllib.TOMLDecodeError) as e:
        problems = [f"unreadable: {e}"]
    for p in problems:
        print(f"checkpoint_frame.py: {args[0]}: {p}", file=sys.stderr)
    if not problems:
        print(f"checkpoint_frame.py: {args[0]}: the checkpoint's discs give the last sample's counts and h")
    sys.exit(1 if problems else 0)
