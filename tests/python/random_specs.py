"""Seeded random TLTL specs for the differential tests of the Python module (after
tests/codegen/random_specs.cc): three flavors of state and atoms, formulas over every
operator and bound, temporal left operands of U and T."""

import random

FLAVORS = [
    # unnormalized, rho_max infinite
    ("state x, y\noption normalize = off\n",
     ["x < 0", "x > 0.5", "y <= 0", "y >= -0.5", "x + y < 0.5", "x - y > 0", "abs(x) < 0.5",
      "dist([x, y], [0.5, 0]) < 1"]),
    # a finite rho_max that atoms can exceed
    ("state x, y\noption normalize = off\noption rho_max = 0.75\n",
     ["x < 0", "x > 0.5", "y <= 0", "y >= -0.5", "2 * x + y < 0.5", "x - y > 0"]),
    # normalized bounded fields and an explicit scale
    ("state x in [-1, 1], y in [-1, 1]\noption rho_max = 2\n",
     ["x < 0", "x > 0.5", "y <= 0", "y >= -0.5", "x * y < 0.25", "x < y scale 4"]),
]


class FormulaGen:
    def __init__(self, seed, atoms):
        self.rng = random.Random(seed)
        self.atoms = atoms

    def leaf(self):
        k = self.rng.randint(0, len(self.atoms) + 1)
        if k == len(self.atoms):
            return "true"
        if k == len(self.atoms) + 1:
            return "false"
        return f"({self.atoms[k]})"

    def bounds(self):
        lo = self.rng.randint(0, 3)
        hi = lo + (self.rng.randint(4, 11) if self.rng.randint(0, 4) == 0 else self.rng.randint(0, 3))
        return f"[{lo},{hi}]"

    def formula(self, depth):
        if depth <= 0:
            return self.leaf()
        pick = self.rng.randint(0, 15)
        sub = lambda: self.formula(depth - 1 - self.rng.randint(0, 1))
        if pick == 0:
            return self.leaf()
        if pick == 1:
            return f"(!{sub()})"
        if pick in (2, 3, 4):
            op = {2: "&&", 3: "||", 4: "->"}[pick]
            return f"({sub()} {op} {sub()})"
        if pick in (5, 6, 7):
            return f"({'XFG'[pick - 5]} {sub()})"
        if pick in (8, 9):
            return f"({'FG'[pick - 8]}{self.bounds()} {sub()})"
        if pick in (10, 11):
            return f"({sub()} U {sub()})"
        if pick == 12:
            return f"({sub()} U{self.bounds()} {sub()})"
        if pick in (13, 14):
            return f"({sub()} T {sub()})"
        return f"(X (X {sub()}))"

    def temporal_left(self, depth):
        op = self.rng.choice(["F", "G", "X", "F[0,2]", "G[1,2]"])
        left = f"({op} {self.formula(depth - 1)})"
        r = self.rng.randint(0, 2)
        binary = " T " if r == 0 else (" U " if self.rng.randint(0, 1) else f" U{self.bounds()} ")
        return f"({left}{binary}{self.formula(depth - 1)})"


def random_spec(seed, count):
    """The text of a spec with `count` random formulas f0, f1, ... (flavor by seed)."""
    header, atoms = FLAVORS[seed % len(FLAVORS)]
    gen = FormulaGen(seed, atoms)
    lines = [f"# random spec, seed {seed}", header.rstrip("\n")]
    for i in range(count):
        depth = gen.rng.randint(1, 4)
        text = gen.temporal_left(depth) if i % 4 == 3 else gen.formula(depth)
        lines.append(f"formula f{i} = {text}")
    return "\n".join(lines) + "\n"
