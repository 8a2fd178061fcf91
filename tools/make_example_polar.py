#!/usr/bin/env python3
"""Writes examples/airfoils/naca2412-illustrative.txt, a polar in XFOIL's save-file format.

The numbers are NOT XFOIL's: they are a smooth, plausible stand-in for a NACA 2412 at
Re = 3e6 so that the example model (examples/naca-and-polar.toml) and the tests have a polar
file in the exact layout XFOIL's PACC command writes (header, "Mach = ... Re = ... e 6 ...
Ncrit = ..." line, column names, dashes, fixed-width rows). Replace it with a real XFOIL or
XFLR5 polar of your section.

- attached lift: cl = 0.105 (alpha + 2.1) per degree (Abbott & von Doenhoff, Theory of Wing
  Sections, App. IV: NACA 2412, slope about 0.105 / deg, zero lift near -2.1 deg);
- stall: above 10 deg the slope falls linearly to zero at 16 deg, then lift drops by 0.06 per
  degree (and the same, mirrored, below -10 deg down to -14 deg);
- drag: cd = 0.0058 + 0.0060 (cl - 0.25)^2, plus 0.0015 (alpha - 10)^2 per degree^2 past 10 deg
  (and past -10 deg), pressure drag CDp a third of it in attached flow;
- cm = -0.050 about the quarter chord in attached flow, falling off past stall;
- transition: top from 0.70 at 0 deg moving forward, bottom moving aft, clamped to 0.01 ... 1.

Run `python3 tools/make_example_polar.py` to rewrite it, `--check` to verify the file.
"""

import pathlib
import sys

OUT = (pathlib.Path(__file__).resolve().parent.parent / "examples" / "airfoils"
       / "naca2412-illustrative.txt")


def row(alpha):
    a = alpha
    if a > 10.0:
        s = min(a, 16.0) - 10.0
        cl = 0.105 * (12.1 + s - s * s / 12.0) - 0.06 * max(a - 16.0, 0.0)
    elif a < -10.0:
        s = -10.0 - max(a, -14.0)
        cl = 0.105 * (-7.9 - s + s * s / 8.0) + 0.06 * max(-14.0 - a, 0.0)
    else:
        cl = 0.105 * (a + 2.1)
    past = max(abs(a) - 10.0, 0.0)
    cd = 0.0058 + 0.0060 * (cl - 0.25) ** 2 + 0.0015 * past * past
    cdp = cd / 3.0 + 0.0015 * past * past * 0.6
    cm = -0.050 - 0.0015 * past * past
    top = min(max(0.70 - 0.045 * a, 0.01), 1.0)
    bot = min(max(0.60 + 0.045 * a, 0.01), 1.0)
    return "%8.3f %8.4f %9.5f %9.5f %8.4f %8.4f %8.4f" % (a, cl, cd, min(cdp, cd), cm, top, bot)


def text():
    lines = [
        " ",
        "       Polar in XFOIL's save-file format; illustrative numbers, not XFOIL's",
        "       (written by tools/make_example_polar.py)",
        " ",
        " Calculated polar for: NACA 2412 (illustrative)",
        " ",
        " 1 1 Reynolds number fixed          Mach number fixed         ",
        " ",
        " xtrf =   1.000 (top)        1.000 (bottom)  ",
        " Mach =   0.000     Re =     3.000 e 6     Ncrit =   9.000",
        " ",
        "  alpha    CL        CD       CDp       CM     Top_Xtr  Bot_Xtr",
        " ------ -------- --------- --------- -------- -------- --------",
    ]
    for i in range(-16, 41):  # -8 ... 20 deg by 0.5
        lines.append(" " + row(i * 0.5))
    return "\n".join(lines) + "\n"


def main(argv):
    t = text()
    if "--check" in argv:
        if OUT.read_text() != t:
            print(f"{OUT} differs from what {__file__} writes; rerun it", file=sys.stderr)
            return 1
        return 0
    OUT.write_text(t)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
