#!/usr/bin/env python3
"""Writes the oracle probe scene for one standard include file.

Usage: make-probe.py INCLUDE_DIR NAME.inc [CALLS_DIR]
The identifiers are listed from the file of that name in INCLUDE_DIR (POV-Ray's own folder, so
the probe covers every name POV-Ray declares). Each identifier is probed by kind:
  values (floats, vectors, colours)  -> #debug of all five components (vstr, 10 decimals)
  strings                            -> #debug of the text
  arrays of values or strings        -> #debug of every element
  user functions                     -> #debug of values at fixed sample points
  transforms and splines             -> #debug of points they map
  objects                            -> #debug of extents, an inside() grid and traced rays
  textures, pigments, finishes, ...  -> a tile in the probe image (a sphere using it)
Macros are probed by calls written by hand in CALLS_DIR/NAME.pov (appended to the probe).
A coverage line "coverage NAME: probed/total ..." goes to stderr.
"""
import os
import re
import sys

OBJECTS = {"sphere", "box", "cylinder", "cone", "torus", "plane", "quadric", "poly", "cubic",
           "quartic", "union", "intersection", "difference", "merge", "object", "superellipsoid",
           "blob", "lathe", "prism", "sor", "text", "mesh", "mesh2", "isosurface", "disc",
           "height_field", "triangle", "smooth_triangle", "bicubic_patch", "sphere_sweep",
           "parametric", "polygon", "julia_fractal", "light_group", "ovus", "lemon"}
TILES = {"texture", "pigment", "finish", "normal", "material", "interior", "color_map",
         "colour_map", "pigment_map", "normal_map", "texture_map", "slope_map"}
VALUE_START = re.compile(r"^(rgb|rgbf|rgbt|rgbft|srgb\w*|color|colour|<|-|\+|\(|\d|\.\d|"
                         r"[a-z_]+\(|true\b|false\b|on\b|off\b|yes\b|no\b|red|green|blue|filter|transmit|gray|pi\b|x\b|y\b|z\b|t\b)")


# Files that use names of other files without including them (as in POV-Ray); the probe
# includes these first, as a scene using the file must.
PREREQ = {
    "stones.inc": ["colors.inc"], "stones1.inc": ["colors.inc"], "stones2.inc": ["colors.inc"],
    "stoneold.inc": ["colors.inc"], "skies.inc": ["colors.inc"], "shapes2.inc": ["shapes.inc"],
    "shapesq.inc": ["shapes.inc"], "stdcam.inc": ["colors.inc"], "glass_old.inc": ["colors.inc"],
    "woods.inc": [], "stars.inc": ["colors.inc"], "makegrass.inc": ["colors.inc"],
}


def strip_comments(text):
    text = re.sub(r"//[^\n]*", "", text)
    out, depth, i = [], 0, 0
    while i < len(text):
        if text.startswith("/*", i):
            depth += 1
            i += 2
        elif depth and text.startswith("*/", i):
            depth -= 1
            i += 2
        else:
            if not depth:
                out.append(text[i])
            i += 1
    return "".join(out)


def declarations(text):
    """Top-level #declare names (outside macros) with the start of their right-hand side."""
    body = strip_comments(text)
    found, order = {}, []
    macros, depth_in_macro = [], 0
    for m in re.finditer(r"#\s*(declare|macro|if|ifdef|ifndef|while|for|switch|end)\b", body):
        word = m.group(1)
        if word == "macro":
            name = re.match(r"\s*(\w+)", body[m.end():]).group(1)
            macros.append(name)
            depth_in_macro += 1
        elif word in ("if", "ifdef", "ifndef", "while", "for", "switch"):
            if depth_in_macro:
                depth_in_macro += 1
        elif word == "end":
            if depth_in_macro:
                depth_in_macro -= 1
        elif word == "declare" and not depth_in_macro:
            dm = re.match(r'\s*(?:deprecated\s+(?:once\s+)?"[^"]*"\s*)?(\w+)\s*(\[[^\]]*\])?\s*=\s*', body[m.end():])
            if not dm or dm.group(2):
                continue
            name, rhs = dm.group(1), body[m.end() + dm.end():m.end() + dm.end() + 3000].lstrip()
            rhs = rhs.split("#declare")[0]
            if name.endswith("_Inc_Temp") or name.endswith("_INC_Temp") or rhs.startswith("version"):
                continue
            if name not in found:
                order.append(name)
            found[name] = rhs
    return order, found, sorted(set(macros), key=macros.index)


def kind_of(rhs, known):
    first = re.match(r"[A-Za-z_]\w*|\S", rhs).group(0)
    if first in TILES:
        return "colour_map" if first == "colour_map" else first
    if first in OBJECTS:
        # inside() needs a solid; surfaces are probed by extents and rays only
        if re.search(r"\b(triangle|smooth_triangle|polygon|disc|mesh|mesh2|bicubic_patch)\b", rhs):
            return "surface"
        return "object"
    if first == "function":
        return "pigment_function" if re.match(r"function\s*\{\s*pigment\b", rhs) else "function"
    if first == "array":
        inner = rhs[rhs.find("{") + 1:].lstrip()
        if inner.startswith('"'):
            return "string_array"
        w = re.match(r"[A-Za-z_]\w*", inner)
        if w and (w.group(0) in OBJECTS or w.group(0) in TILES):
            return "other"
        return "value_array"
    if first in ("transform",):
        return "transform"
    if first == "spline":
        return "spline"
    if first in ("camera", "light_source", "fog", "rainbow", "sky_sphere", "media", "density",
                 "photons", "radiosity"):
        return first if first == "sky_sphere" else "other"
    if first == '"' or re.match(r"(concat|str|chr|substr|strupr|strlwr|vstr|datetime)\(", rhs):
        return "string"
    if first in known:
        if re.match(r"\w+\s*\(", rhs) and known[first] in ("function", "macro"):
            return "value"
        return known[first]
    if VALUE_START.match(rhs) or re.match(r"[A-Z]\w*\s*[-+*/]", rhs):
        return "value"
    return "other"


WORDS = {"one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7, "eight": 8,
         "nine": 9, "ten": 10}


def extra_params(original, name):
    """Extra parameter count of an internal function, from the notes after its declaration."""
    m = re.search(r"#declare\s+" + name + r"\s*=\s*function\s*\{\s*internal\((\d+)\)\s*\}(.*?)(?=#declare|\Z)",
                  original, re.S)
    if not m:
        return None
    notes = m.group(2)
    p = re.search(r"Parameters?:([^\n]*)", notes)
    if p and re.search(r"P\d", p.group(1)):
        return len([a for a in p.group(1).split(",") if a.strip()]) - 3
    w = re.search(r"(\w+) extra parameters? required", notes, re.I)
    if w and w.group(1).lower() in WORDS:
        return WORDS[w.group(1).lower()]
    return len(re.findall(r"^\s*//\s*\d+\.", notes, re.M))


def probe_value(name):
    return f'#debug concat("{name} = ", vstr(5, {name}, ", ", 0, 10), "\\n")\n'


def probe(name, kind, original, tiles):
    out = []
    if kind == "value":
        out.append(probe_value(name))
    elif kind == "string":
        out.append(f'#debug concat("{name} = \\"", {name}, "\\"\\n")\n')
    elif kind in ("value_array", "string_array"):
        item = (f'vstr(5, {name}[Probe_I], ", ", 0, 10)' if kind == "value_array"
                else f'{name}[Probe_I]')
        out.append(f'#for (Probe_I, 0, dimension_size({name}, 1) - 1)\n'
                   f'  #ifdef ({name}[Probe_I]) #debug concat("{name}[", str(Probe_I, 0, 0), "] = ", {item}, "\\n") #end\n'
                   f'#end\n')
    elif kind == "pigment_function":
        out.append(f'#for (Probe_I, 0, 26)\n'
                   f'  #local Probe_P = <mod(Probe_I, 3) - 1.1, mod(div(Probe_I, 3), 3) - 0.9, div(Probe_I, 9) - 0.8> * 1.7;\n'
                   f'  #debug concat("{name}(", vstr(3, Probe_P, ",", 0, 2), ") = ", vstr(5, {name}(Probe_P.x, Probe_P.y, Probe_P.z), ", ", 0, 10), "\\n")\n'
                   f'#end\n')
    elif kind == "function":
        n = extra_params(original, name)
        if n is None:
            m = re.search(r"#declare\s+" + name + r"\s*=\s*function\s*\(([^)]*)\)", original)
            count = len(m.group(1).split(",")) if m else 3
        else:
            count = 3 + n
        args = ["Probe_P.x", "Probe_P.y", "Probe_P.z"] + [str(0.3 + 0.2 * i) for i in range(count - 3)]
        args = args[:count]
        out.append(f'#for (Probe_I, 0, 26)\n'
                   f'  #local Probe_P = <mod(Probe_I, 3) - 1.1, mod(div(Probe_I, 3), 3) - 0.9, div(Probe_I, 9) - 0.8>;\n'
                   f'  #debug concat("{name}(", vstr(3, Probe_P, ",", 0, 2), ") = ", str({name}({", ".join(args)}), 0, 10), "\\n")\n'
                   f'#end\n')
    elif kind == "transform":
        out.append(f'#local Probe_F = function {{ transform {{ {name} }} }}\n'
                   f'#debug concat("{name} = ", vstr(3, Probe_F(0, 0, 0), ",", 0, 10), " ", '
                   f'vstr(3, Probe_F(1, 2, 3), ",", 0, 10), " ", vstr(3, Probe_F(-1, 0.5, 2), ",", 0, 10), "\\n")\n')
    elif kind == "spline":
        out.append(f'#for (Probe_I, 0, 10)\n'
                   f'  #debug concat("{name}(", str(Probe_I / 10, 0, 1), ") = ", vstr(5, {name}(Probe_I / 10), ", ", 0, 10), "\\n")\n'
                   f'#end\n')
    elif kind in ("object", "surface"):
        out.append(f'Probe_Object({name}, "{name}", {int(kind == "object")})\n')
    elif kind == "sky_sphere":
        tiles.append((name, kind))
        return "tile"
    elif kind in TILES or kind == "colour_map":
        tiles.append((name, kind))
        return "tile"
    else:
        return None
    return "".join(out)


TILE_BODY = {
    "texture": "texture {{ {n} }}",
    "pigment": "pigment {{ {n} }} finish {{ ambient 0.2 diffuse 0.8 }}",
    "finish": "pigment {{ rgb <0.8, 0.5, 0.3> }} finish {{ {n} }}",
    "normal": "pigment {{ rgb 0.8 }} normal {{ {n} }}",
    "material": "material {{ {n} }}",
    "interior": "material {{ texture {{ pigment {{ rgbf <0.9, 0.9, 0.9, 0.9> }} }} interior {{ {n} }} }}",
    "color_map": "pigment {{ gradient x color_map {{ {n} }} scale 0.9 translate -0.45 * x }}",
    "colour_map": "pigment {{ gradient x color_map {{ {n} }} scale 0.9 translate -0.45 * x }}",
    "pigment_map": "pigment {{ gradient x pigment_map {{ {n} }} scale 0.9 translate -0.45 * x }}",
    "normal_map": "pigment {{ rgb 0.8 }} normal {{ gradient x normal_map {{ {n} }} scale 0.9 translate -0.45 * x }}",
    "texture_map": "texture {{ gradient x texture_map {{ {n} }} scale 0.9 translate -0.45 * x }}",
    "slope_map": "pigment {{ rgb 0.8 }} normal {{ gradient x slope_map {{ {n} }} scale 0.9 }}",
}

PRELUDE = """// Oracle probe generated by tests/includes/make-probe.py: prints or draws every identifier
// of %(name)s so that POV-Ray's file and Strale's give the same text and image.
#version 3.7;
global_settings { assumed_gamma 1 max_trace_level 10 }
%(prereq)s#include "%(name)s"
// a second inclusion must be skipped by the guard, and the scene's version must be restored
#include "%(name)s"
#debug concat("version after include: ", str(version, 0, 2), "\n")
// Probe_Fn(F, Label): a float function of x, y, z at 64 points; Probe_V(Label, V): any value.
#macro Probe_Fn(F, Label)
  #local Txt = "";
  #for (I, 0, 63)
    #local P = <mod(I, 4) * 0.37 - 0.61, mod(div(I, 4), 4) * 0.43 - 0.77, div(I, 16) * 0.29 - 0.45>;
    #local Txt = concat(Txt, " ", str(F(P.x, P.y, P.z), 0, 8));
  #end
  #debug concat(Label, ":", Txt, "\n")
#end
#macro Probe_V(Label, V)
  #debug concat(Label, " = ", vstr(5, V, ", ", 0, 10), "\n")
#end
#macro Probe_S(Label, S)
  #debug concat(Label, " = \"", S, "\"\n")
#end
#macro Probe_Object(Obj, Label, Solid)
  #local Lo = min_extent(Obj);
  #local Hi = max_extent(Obj);
  #debug concat(Label, " extent ", vstr(3, Lo, ",", 0, 6), " .. ", vstr(3, Hi, ",", 0, 6), "\\n")
  #local Bits = "";
  #if (Solid) #for (K, 0, 10)
    #for (J, 0, 10)
      #local Row = 0;
      #for (I, 0, 10)
        #local Row = Row * 2 + inside(Obj, <I, J, K> * 0.41 - 2.05 + <0.013, 0.007, 0.003>);
      #end
      #local Bits = concat(Bits, str(Row, 0, 0), " ");
    #end
  #end
  #debug concat(Label, " inside ", Bits, "\\n") #end
  #for (R, 0, 5)
    #local From = vrotate(<0.31, 0.17, -6>, <R * 37, R * 61, 0>);
    #local N = <0, 0, 0>;
    #local Hit = trace(Obj, From, -From + <0.05, -0.03, 0.02> * R, N);
    #debug concat(Label, " ray ", str(R, 0, 0), " ", vstr(3, Hit, ",", 0, 6), " n ", vstr(3, N, ",", 0, 6), "\\n")
  #end
#end
"""


def main():
    inc_dir, name = sys.argv[1], sys.argv[2]
    calls_dir = sys.argv[3] if len(sys.argv) > 3 else None
    original = open(os.path.join(inc_dir, name), encoding="latin-1").read()
    known = {}
    # kinds of identifiers declared in the other standard files, for "#declare A = B" chains
    for other in sorted(os.listdir(inc_dir)):
        if other.endswith(".inc") and other != name:
            o, f, _ = declarations(open(os.path.join(inc_dir, other), encoding="latin-1").read())
            for n in o:
                known.setdefault(n, kind_of(f[n], known))
    order, found, macros = declarations(original)
    tiles, body, unprobed = [], [], []
    for m in macros:
        known.setdefault(m, "macro")
    for n in order:
        known[n] = kind_of(found[n], known)
    for n in order:
        p = probe(n, known[n], original, tiles)
        if p is None:
            unprobed.append(n)
        elif p != "tile":
            body.append(f"#ifdef ({n})\n{p}#else\n#debug \"{n} undefined\\n\"\n#end\n")
    prereq = "".join(f'#include "{p}"\n' for p in PREREQ.get(name, []))
    out = [PRELUDE % {"name": name, "prereq": prereq}]
    out += body
    calls = ""
    if calls_dir and os.path.exists(os.path.join(calls_dir, name[:-4] + ".pov")):
        calls = open(os.path.join(calls_dir, name[:-4] + ".pov")).read()
        out.append(calls)
    # macros the file removes again with #undef are its private helpers
    macros = [m for m in macros if not re.search(r"#\s*undef\s+" + m + r"\b", original)]
    called = [m for m in macros if re.search(r"\b" + m + r"\s*\(", calls)]
    cols = 12
    rows = max(1, (len([t for t in tiles if t[1] != "sky_sphere"]) + cols - 1) // cols)
    out.append(f"// image: {cols} x {rows} tiles\n")
    out.append("#if (clock >= 1) camera { angle 150 location 0 look_at <0, 0.5, 1> } #else\n")
    out.append(f"camera {{ orthographic location <{(cols - 1) / 2}, {-(rows - 1) / 2}, -10> "
               f"direction z right {cols} * x up {rows} * y }}\n#end\n")
    out.append("light_source { <-20, 30, -40> rgb 1 }\nlight_source { <30, 10, -20> rgb 0.4 }\n")
    skies = [n for n, k in tiles if k == "sky_sphere"]
    tiles = [(n, k) for n, k in tiles if k != "sky_sphere"]
    # clock 0 draws the tiles; clock i >= 1 draws sky sphere i alone (the script renders each)
    for i, n in enumerate(skies):
        out.append(f"#if (clock = {i + 1}) sky_sphere {{ {n} }} #end\n")
    out.append("#if (clock = 0)\n")
    out.append("plane { z, 2 pigment { checker rgb 0.2 rgb 0.9 scale 0.25 } finish { ambient 0.3 } }\n")
    out.append("background { rgb <0.1, 0.2, 0.3> }\n")
    for i, (n, k) in enumerate(tiles):
        tb = TILE_BODY.get(k, "texture {{ pigment {{ rgb 1 }} }}").format(n=n)
        if k == "sky_sphere":
            tb = "pigment { rgb 1 }"
        out.append(f"#ifdef ({n}) sphere {{ 0, 0.45 {tb} translate <{i % cols}, {-(i // cols)}, 0> }} #end\n")
    out.append("#end\n")
    out.append(f"#debug \"probe image {cols}x{rows} tiles\\n\"\n")
    sys.stdout.write("".join(out))
    probed = len(order) - len(unprobed)
    sys.stderr.write(f"coverage {name}: identifiers {probed}/{len(order)}, macros {len(called)}/{len(macros)}"
                     + (f"; unprobed: {' '.join(unprobed)}" if unprobed else "")
                     + (f"; macros not called: {' '.join(m for m in macros if m not in called)}"
                        if len(called) < len(macros) else "") + "\n")
    print(f"{cols} {rows} {len(skies)}", file=open(os.environ.get("PROBE_SIZE_FILE", os.devnull), "w"))
    ours = os.environ.get("PROBE_OURS_DIR")
    if ours:
        # every name POV-Ray's file declares must be declared by ours too
        path = os.path.join(ours, name)
        text = strip_comments(open(path, encoding="latin-1").read()) if os.path.exists(path) else ""
        missing = [n for n in order + macros
                   if not re.search(r'#\s*(declare|macro)\s+(deprecated\s+(once\s+)?"[^"]*"\s*)?' + n + r"\b", text)]
        if missing:
            sys.stderr.write(f"MISSING in Strale's {name}: {' '.join(missing)}\n")


if __name__ == "__main__":
    main()
