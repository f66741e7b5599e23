#!/usr/bin/env python3
"""Independent checker of interlock-certificate/1 files (docs/formats.md): python3 check_certificate.py FILE...

Standard library only, no code shared with interlock: it recomputes every row from the embedded
interlock-contacts/1 document, follows the tree checking that every split and choice covers all cases, and
checks every combination exactly. Exit status: 0 all valid, 1 a certificate invalid (the first failing node
named by its JSON pointer), 2 a file unreadable or malformed.
"""
import json
import sys
from fractions import Fraction

class Malformed(Exception):
    """The document is not a well-formed certificate (exit 2)."""

class Invalid(Exception):
    """A well-formed certificate that does not prove its claim (exit 1)."""

    def __init__(self, path, reason):
        super().__init__(reason)
        self.path, self.reason = path or "/", reason

class Literal(str):
    """The text of a JSON number literal (never read through a float)."""

def no_duplicates(pairs):
    keys = [key for key, _ in pairs]
    if len(set(keys)) != len(keys):
        raise Malformed("duplicate key in an object: %r" % sorted(keys))
    return dict(pairs)

def child(pointer, key):
    return pointer + "/" + str(key).replace("~", "~0").replace("/", "~1")

def number(value, at):
    body = value[1:] if isinstance(value, str) and value[:1] in "+-" else value
    try:
        if not isinstance(value, str) or not body or body != body.strip() or body[:1] in "+-_" or "_" in body:
            raise ValueError
        return Fraction(value)
    except (ValueError, ZeroDivisionError):
        raise Malformed("%s: malformed number %r" % (at, value))

def obj(value, at, keys, required=()):
    if not isinstance(value, dict):
        raise Malformed("%s: expected an object" % (at or "/"))
    for key in value:
        if key not in keys:
            raise Malformed("%s: unknown key %r (allowed: %s)" % (at or "/", key, ", ".join(keys)))
    for key in required:
        if key not in value:
            raise Malformed("%s: missing key %r" % (at or "/", key))
    return value

def arr(value, at, size=None):
    if not isinstance(value, list):
        raise Malformed("%s: expected an array" % at)
    if size is not None and len(value) != size:
        raise Malformed("%s: %d components, %d expected" % (at, len(value), size))
    return value

def numbers(value, at, size):
    return [number(x, child(at, i)) for i, x in enumerate(arr(value, at, size))]

def text(value, at):
    if not isinstance(value, str) or isinstance(value, Literal):
        raise Malformed("%s: expected a string" % at)
    return value

def index(value, at, count, what):
    if not isinstance(value, Literal) or not value.isdigit():
        raise Malformed("%s: %s must be a nonnegative JSON integer" % (at, what))
    if int(value) >= count:
        raise Malformed("%s: %s %s out of range (%d in all)" % (at, what, value, count))
    return int(value)

def rank(rows):
    rows = [list(r) for r in rows]
    r = 0
    for col in range(len(rows[0]) if rows else 0):
        pivot = next((i for i in range(r, len(rows)) if rows[i][col] != 0), None)
        if pivot is not None:
            rows[r], rows[pivot] = rows[pivot], rows[r]
            for i in range(r + 1, len(rows)):
                f = rows[i][col] / rows[r][col]
                if f:
                    rows[i] = [a - f * b for a, b in zip(rows[i], rows[r])]
            r += 1
    return r

class Checker:
    def __init__(self, doc):
        self.doc = obj(doc, "", ("format", "description", "claim", "motion", "hands", "contacts", "bodies",
                                 "fixed", "separation", "motion_field", "tree"),
                       ("format", "claim", "motion", "hands", "contacts", "bodies"))
        if doc["format"] != "interlock-certificate/1":
            raise Malformed("/format: not interlock-certificate/1")
        self.claim = self.choice("claim", ("interlocked", "separable", "locked", "mobile"))
        self.rigid = self.choice("motion", ("translation", "rigid")) == "rigid"
        self.any = self.choice("hands", ("two", "any")) == "any"
        if self.any != (self.claim in ("locked", "mobile")):
            raise Malformed("/claim: claim %r does not go with hands %r" % (self.claim, doc["hands"]))
        self.read_contacts(doc["contacts"])
        self.read_bodies()
        self.nodes = 0

    def choice(self, key, allowed):
        value = text(self.doc[key], "/" + key)
        if value not in allowed:
            raise Malformed("/%s: unsupported %s %r" % (key, key, value))
        return value

    def part(self, value, at):
        if isinstance(value, Literal):
            return index(value, at, len(self.parts), "part index")
        name = text(value, at)
        if name not in self.part_index:
            raise Malformed("%s: unknown part %r" % (at, name))
        return self.part_index[name]

    def point_plane(self, c, at):
        if self.ambient is None:
            self.ambient = len(arr(c.get("point"), child(at, "point")))
            if self.ambient not in (2, 3):
                raise Malformed("%s: a point has 2 or 3 components" % child(at, "point"))
        p = numbers(c["point"], child(at, "point"), self.ambient)
        n = numbers(c["normal"], child(at, "normal"), self.ambient)
        if not any(n):
            raise Malformed("%s: zero normal" % child(at, "normal"))
        if not self.rigid:
            return n
        if self.ambient == 2:
            return n + [p[0] * n[1] - p[1] * n[0]]
        return n + [p[1] * n[2] - p[2] * n[1], p[2] * n[0] - p[0] * n[2], p[0] * n[1] - p[1] * n[0]]

    def ends(self, c, at):
        moving, fixed = self.part(c["moving"], child(at, "moving")), self.part(c["fixed"], child(at, "fixed"))
        if moving == fixed:
            raise Malformed("%s: a contact of a part with itself" % at)
        return moving, fixed

    def read_contacts(self, doc):
        at = "/contacts"
        obj(doc, at, ("format", "description", "parts", "contacts", "union_contacts", "analysis"),
            ("format", "parts", "contacts"))
        if doc["format"] != "interlock-contacts/1":
            raise Malformed("/contacts/format: the embedded document must be interlock-contacts/1")
        self.parts = [text(p, child("/contacts/parts", i)) for i, p in enumerate(arr(doc["parts"], "/contacts/parts"))]
        self.part_index = {name: i for i, name in enumerate(self.parts)}
        if len(self.part_index) != len(self.parts):
            raise Malformed("/contacts/parts: duplicate part names")
        self.ambient = None
        self.contacts = []  # (moving, fixed, [alternative rows]); regular contacts first
        for k, c in enumerate(arr(doc["contacts"], "/contacts/contacts")):
            ck = child("/contacts/contacts", k)
            obj(c, ck, ("moving", "fixed", "point", "normal"), ("moving", "fixed", "point", "normal"))
            self.contacts.append(self.ends(c, ck) + ([[self.point_plane(c, ck)]],))
        self.regular = len(self.contacts)
        for u, c in enumerate(arr(doc.get("union_contacts", []), "/contacts/union_contacts")):
            cu = child("/contacts/union_contacts", u)
            obj(c, cu, ("moving", "fixed", "any_of"), ("moving", "fixed", "any_of"))
            alternatives = []
            for a, alt in enumerate(arr(c["any_of"], child(cu, "any_of"))):
                ca = child(child(cu, "any_of"), a)
                if not arr(alt, ca):
                    raise Malformed("%s: an empty alternative" % ca)
                alternatives.append([self.point_plane(obj(pp, child(ca, i), ("point", "normal"), ("point", "normal")),
                                                      child(ca, i)) for i, pp in enumerate(alt)])
            if not alternatives:
                raise Malformed("%s: no alternatives" % child(cu, "any_of"))
            self.contacts.append(self.ends(c, cu) + (alternatives,))
        self.ambient = self.ambient or 3
        self.motion_dimension = (3 if self.ambient == 2 else 6) if self.rigid else self.ambient

    def read_bodies(self):
        self.body_of = [None] * len(self.parts)
        self.duplicates = []
        bodies = arr(self.doc["bodies"], "/bodies")
        for b, members in enumerate(bodies):
            for i, p in enumerate(arr(members, child("/bodies", b))):
                p = self.part(p, child(child("/bodies", b), i))
                if self.body_of[p] is not None:
                    self.duplicates.append((child(child("/bodies", b), i), p))
                self.body_of[p] = b
        self.body_count = len(bodies)
        self.fixed = [self.part(p, child("/fixed", i)) for i, p in enumerate(arr(self.doc.get("fixed", []), "/fixed"))]

    def check_bodies(self):
        for at, p in self.duplicates:
            raise Invalid(at, "part %r is in two bodies" % self.parts[p])
        for p in (p for p, b in enumerate(self.body_of) if b is None):
            raise Invalid("/bodies", "part %r is in no body" % self.parts[p])
        if self.body_count < 2:
            raise Invalid("/bodies", "fewer than two bodies")
        for b in range(self.body_count):
            if b not in self.body_of:
                raise Invalid(child("/bodies", b), "an empty body")
        self.ground = self.body_of[self.fixed[0]] if self.fixed else 0
        if any(self.body_of[p] != self.ground for p in self.fixed):
            raise Invalid("/fixed", "the fixed parts are not all in one body")
        self.dimension = self.motion_dimension * ((self.body_count - 1) if self.any else 1)

    def check(self):
        self.check_bodies()
        if self.claim == "separable":
            return self.check_separation()
        if self.claim == "mobile":
            return self.check_motion_field()
        self.side = [-1 if b == self.ground else 0 for b in range(self.body_count)]
        self.chosen = {}
        if "tree" not in self.doc:
            raise Malformed("/: missing key 'tree'")
        self.node(self.doc["tree"], "/tree")

    def usable(self, k):
        if self.any:
            return self.body_of[self.contacts[k][0]] != self.body_of[self.contacts[k][1]]
        return self.orientation(k, self.side)

    def expand(self, row, k):
        out = [Fraction(0)] * self.dimension
        for part, sign in ((self.contacts[k][0], 1), (self.contacts[k][1], -1)):
            b = self.body_of[part]
            if b != self.ground:
                offset = (b if b < self.ground else b - 1) * self.motion_dimension
                out[offset:offset + len(row)] = [sign * x for x in row]
        return out

    def allows(self, alternatives, twist, sign):
        return any(all(sign * sum(a * x for a, x in zip(row, twist)) >= 0 for row in alt) for alt in alternatives)

    def check_motion_field(self):
        field = obj(self.doc.get("motion_field"), "/motion_field", self.parts)
        twist = [numbers(field[p], child("/motion_field", p), self.motion_dimension) if p in field
                 else [Fraction(0)] * self.motion_dimension for p in self.parts]
        body_twist = {}
        for p, name in enumerate(self.parts):
            if body_twist.setdefault(self.body_of[p], twist[p]) != twist[p]:
                raise Invalid("/motion_field", "part %r moves unlike the rest of its body" % name)
            if p in self.fixed and any(twist[p]):
                raise Invalid("/motion_field", "fixed part %r moves" % name)
        if all(t == twist[0] for t in twist):
            raise Invalid("/motion_field", "every part has the same twist: nothing moves relative to the rest")
        for k, (moving, fixed, alternatives) in enumerate(self.contacts):
            if not self.allows(alternatives, [a - b for a, b in zip(twist[moving], twist[fixed])], 1):
                raise Invalid("/motion_field", "the motion field violates " + self.name(k))

    def orientation(self, k, side):
        moving, fixed, _ = self.contacts[k]
        a, b = side[self.body_of[moving]], side[self.body_of[fixed]]
        return a if a and b and a != b else 0

    def name(self, k):
        return "contact %d" % k if k < self.regular else "union contact %d" % (k - self.regular)

    def check_separation(self):
        s = obj(self.doc.get("separation"), "/separation", ("subset", "twist"), ("subset", "twist"))
        moving = {self.part(p, child("/separation/subset", i)) for i, p in enumerate(arr(s["subset"], "/separation/subset"))}
        twist = numbers(s["twist"], "/separation/twist", self.motion_dimension)
        side = [-1] * self.body_count
        for p in moving:
            side[self.body_of[p]] = 1
            if p in self.fixed:
                raise Invalid("/separation/subset", "fixed part %r moves" % self.parts[p])
        for p in (p for p in range(len(self.parts)) if (p in moving) != (side[self.body_of[p]] == 1)):
            raise Invalid("/separation/subset", "part %r is cut off from its body" % self.parts[p])
        if 1 not in side or -1 not in side:
            raise Invalid("/separation/subset", "nothing moves" if 1 not in side else "everything moves")
        if not any(twist):
            raise Invalid("/separation/twist", "the twist is zero")
        for k, (_, _, alternatives) in enumerate(self.contacts):
            sign = self.orientation(k, side)
            if sign and not self.allows(alternatives, twist, sign):
                raise Invalid("/separation", "the twist violates " + self.name(k))

    def node(self, node, path):
        self.nodes += 1
        if not isinstance(node, dict) or not node:
            raise Malformed("%s: expected a tree node" % path)
        if self.any and ("split" in node or "no_mover" in node):
            raise Invalid(path, "a multi-handed proof has only choose, spans and zero nodes")
        if "split" in node:
            return self.split(obj(node, path, ("split", "moves", "stays")), path)
        if "choose" in node:
            return self.choose(obj(node, path, ("choose", "options"), ("options",)), path)
        if "zero" in node:
            return self.zero(obj(node, path, ("zero",))["zero"], path)
        if "spans" in node:
            return self.spans(obj(node, path, ("spans",))["spans"], path)
        if obj(node, path, ("no_mover",))["no_mover"] is not True:
            raise Malformed("%s/no_mover: expected true" % path)
        for b in (b for b, s in enumerate(self.side) if s != -1):
            raise Invalid(path, "no_mover, but body %d %s" % (b, "moves" if self.side[b] == 1 else "is undecided"))

    def split(self, node, path):
        b = index(node["split"], child(path, "split"), self.body_count, "body index")
        if self.side[b]:
            raise Invalid(path, "body %d is split again on its path" % b)
        for branch, s in (("moves", 1), ("stays", -1)):
            if branch not in node:
                raise Invalid(path, 'the split of body %d has no "%s" branch: those assignments are not covered' % (b, branch))
            self.side[b] = s
            self.node(node[branch], child(path, branch))
        self.side[b] = 0

    def choose(self, node, path):
        u = index(node["choose"], child(path, "choose"), len(self.contacts) - self.regular, "union contact index")
        k = self.regular + u
        if not self.usable(k):
            raise Invalid(path, "union contact %d is not between %s" % (u, self.what()))
        if k in self.chosen:
            raise Invalid(path, "union contact %d is chosen again on its path" % u)
        options = arr(node["options"], child(path, "options"))
        if len(options) != len(self.contacts[k][2]):
            raise Invalid(path, "union contact %d has %d alternatives but %d options: not every case is covered"
                          % (u, len(self.contacts[k][2]), len(options)))
        for a, option in enumerate(options):
            self.chosen[k] = a
            self.node(option, child(child(path, "options"), a))
        del self.chosen[k]

    def row(self, ref, at, path):
        if isinstance(ref, dict) and "contact" in ref:
            k = index(obj(ref, at, ("contact",))["contact"], child(at, "contact"), self.regular, "contact index")
            alternative, c = 0, 0
        else:
            obj(ref, at, ("union", "constraint"), ("union", "constraint"))
            u = index(ref["union"], child(at, "union"), len(self.contacts) - self.regular, "union contact index")
            k = self.regular + u
            if k not in self.chosen:
                raise Invalid(path, "row %s: union contact %d has no alternative chosen on this path" % (at, u))
            alternative = self.chosen[k]
            c = index(ref["constraint"], child(at, "constraint"), len(self.contacts[k][2][alternative]),
                      "constraint index")
        if not self.usable(k):
            raise Invalid(path, "row %s: %s is not between %s" % (at, self.name(k), self.what()))
        row = self.contacts[k][2][alternative][c]
        return self.expand(row, k) if self.any else [self.orientation(k, self.side) * x for x in row]

    def what(self):
        return "two bodies" if self.any else "bodies on opposite sides"

    def combine(self, combo, at, path, keys):
        obj(combo, at, keys, keys)
        refs = arr(combo["rows"], child(at, "rows"))
        weights = numbers(combo["weights"], child(at, "weights"), len(refs))
        rows, total = [], [Fraction(0)] * self.dimension
        for i, (ref, w) in enumerate(zip(refs, weights)):
            if w <= 0:
                raise Invalid(path, "weight %d is %s, not positive" % (i, w))
            rows.append(self.row(ref, child(child(at, "rows"), i), path))
            total = [t + w * x for t, x in zip(total, rows[-1])]
        return total, rows

    def zero(self, zero, path):
        at = child(path, "zero")
        total, rows = self.combine(zero, at, path, ("rows", "weights", "basis"))
        if any(total):
            raise Invalid(path, "the weighted rows do not sum to zero")
        basis = arr(zero["basis"], child(at, "basis"))
        if len(basis) != self.dimension:
            raise Invalid(path, "the basis lists %d rows, not D = %d" % (len(basis), self.dimension))
        chosen = [rows[index(b, child(child(at, "basis"), i), len(rows), "row position")] for i, b in enumerate(basis)]
        if rank(chosen) < self.dimension:
            raise Invalid(path, "the basis rows are not linearly independent")

    def spans(self, spans, path):
        at = child(path, "spans")
        if len(arr(spans, at)) != 2 * self.dimension:
            raise Invalid(path, "%d combinations, not 2 D = %d" % (len(spans), 2 * self.dimension))
        for i, combo in enumerate(spans):
            target = [Fraction(0)] * self.dimension
            target[i // 2] = Fraction(1 if i % 2 == 0 else -1)
            if self.combine(combo, child(at, i), path, ("rows", "weights"))[0] != target:
                raise Invalid(path, "combination %d is not its unit vector" % i)

def check_file(path):
    """(exit status, message) for one file."""
    try:
        with open(path, "rb") as f:
            doc = json.loads(f.read().decode("utf-8-sig"), object_pairs_hook=no_duplicates, parse_int=Literal,
                             parse_float=Literal, parse_constant=lambda c: (_ for _ in ()).throw(Malformed(c)))
        checker = Checker(doc)
        checker.check()
        return 0, "%s: valid certificate: %s (%d tree node%s)" % (path, checker.claim, checker.nodes, "s"[:checker.nodes != 1])
    except Invalid as e:
        return 1, "%s: INVALID certificate: at %s: %s" % (path, e.path, e.reason)
    except (OSError, UnicodeDecodeError, ValueError, Malformed, KeyError, TypeError, RecursionError) as e:
        return 2, "%s: %s" % (path, e)

def main(paths):
    sys.setrecursionlimit(20000)  # deeper JSON is refused (RecursionError), not a crash
    results = [check_file(path) for path in paths]
    print("\n".join(message for _, message in results))
    return max((status for status, _ in results), default=2)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
