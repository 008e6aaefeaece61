#!/usr/bin/env python3
"""Layout aid used once to start the data-only include files (textures, stones, woods, ...).

Usage: relayout.py POVRAY_FILE.inc > draft.inc
Reads the declarations of an SDL file token by token (so the identifiers, values and the
structure that decides how a texture renders stay exactly the same), drops every comment and
writes the tokens in Strale's own layout: two-space indentation inside guards and blocks, one
line per short declaration, one item per line in long blocks, numbers in their shortest form
(1.0 -> 1, .5 -> 0.5, which parse to the same doubles). Macros are not carried over: each is
left as a "// MACRO Name(...)" placeholder and written by hand from the documented semantics.
The drafts were then given their own headers and section comments by hand.
"""
import re, sys

def tokens(text):
    i, n = 0, len(text)
    out = []
    while i < n:
        c = text[i]
        if c.isspace():
            i += 1; continue
        if text.startswith('//', i):
            j = text.find('\n', i); i = n if j < 0 else j; continue
        if text.startswith('/*', i):
            depth, i = 1, i + 2
            while i < n and depth:
                if text.startswith('/*', i): depth += 1; i += 2
                elif text.startswith('*/', i): depth -= 1; i += 2
                else: i += 1
            continue
        if c == '"':
            j = i + 1
            while j < n and text[j] != '"':
                j += 2 if text[j] == '\\' else 1
            out.append(text[i:j + 1]); i = j + 1; continue
        if c == '#':
            m = re.compile(r'#\s*([A-Za-z_]+)').match(text, i)
            out.append('#' + m.group(1)); i = m.end(); continue
        m = re.compile(r'(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?').match(text, i)
        if m:
            out.append(num(m.group(0))); i = m.end(); continue
        m = re.compile(r'[A-Za-z_]\w*(\.[A-Za-z_]\w*)*').match(text, i)
        if m:
            out.append(m.group(0)); i = m.end(); continue
        m = re.compile(r'(<=|>=|!=|&|\||[-+*/<>=(){}\[\],;:?!.])').match(text, i)
        out.append(m.group(0)); i = m.end()
    return out

def num(s):
    if 'e' in s.lower():
        return s
    if '.' in s:
        s = s.rstrip('0').rstrip('.')
        if s.startswith('.'): s = '0' + s
        if s == '' : s = '0'
    return s

def norm(toks):
    out = []
    for k, t in enumerate(toks):
        out.append('color' if t == 'colour' else t)
    return out

NOSPACE_BEFORE = {',', ')', ']', ';'}
NOSPACE_AFTER = {'(', '[', '<'}
def join(toks):
    s = ''
    prev = None
    for t in toks:
        if prev is None: s = t
        elif t in NOSPACE_BEFORE or prev in NOSPACE_AFTER: s += t
        elif t == '>' and prev not in ('>',) and angle_open(s): s += t
        elif t == '(' and re.match(r'[A-Za-z_]', prev) and not prev.startswith('#') and prev not in KEYW: s += t
        elif t == '-' and (prev in (',', '(', '<', '=', '*', '/', '+', '-', '{', '[', '?', ':') or prev in ITEMKW): s += ' -'
        elif prev == '-' and (len(s) < 2 or s[-2] in ' <([,') and re.match(r'[\d.A-Za-z_(<]', t) and unary(s): s += t
        else: s += ' ' + t
        prev = t
    return s

KEYW = {'function', 'internal', 'and', 'or'}
def angle_open(s):
    return s.count('<') > s.count('>')
def unary(s):
    b = s[:-1].rstrip()
    return b == '' or b[-1] in ',(<=*/+-{[?:' or b.split(' ')[-1] in ITEMKW

WIDTH = 100
def block_lines(toks, indent):
    """Lays out an expression: one line if short, else break blocks."""
    flat = join(toks)
    if len(flat) + indent <= WIDTH and '{' not in flat[flat.find('{')+1:].replace('{', '', 0) or len(flat) + indent <= 80:
        return [' ' * indent + flat]
    # break at the top-level block
    lines = []
    depth = 0
    cur = []
    items = []  # split into items at depth 1
    head = []
    i = 0
    # find first '{'
    while i < len(toks) and toks[i] != '{':
        head.append(toks[i]); i += 1
    if i == len(toks):
        return [' ' * indent + flat]
    head.append('{')
    i += 1
    depth = 1
    body = []
    while i < len(toks):
        t = toks[i]
        if t == '{': depth += 1
        elif t == '}':
            depth -= 1
            if depth == 0: break
        body.append(t); i += 1
    tail = toks[i:]
    # split body into items: new item at depth 0 before word followed by '{', before '[', after '}' / ']'
    d = 0; item = []
    for k, t in enumerate(body):
        starts = d == 0 and item and (
            (t == '[' ) or (re.match(r'[A-Za-z_#]', t) and k + 1 < len(body) and body[k+1] == '{')
            or item[-1] in ('}', ']') or (re.match(r'[A-Za-z_]', t) and t in ITEMKW))
        if starts:
            items.append(item); item = []
        item.append(t)
        if t in ('{', '['): d += 1
        elif t in ('}', ']'): d -= 1
    if item: items.append(item)
    lines.append(' ' * indent + join(head))
    for it in items:
        lines += block_lines(it, indent + 2)
    lines.append(' ' * indent + join(tail))
    return lines

ITEMKW = {'turbulence','octaves','omega','lambda','scale','rotate','translate','ambient','diffuse','specular',
    'roughness','reflection','phong','phong_size','brilliance','metallic','ior','frequency','phase','matrix',
    'transform','warp','translate','rotate','scale','matrix','bump_size','conserve_energy','caustics','fade_distance','fade_power','irid'}

def layout(toks):
    """Statement-level layout: directives start lines, blocks indent."""
    out = []
    level = 0
    i = 0
    def emit(s):
        out.append('  ' * level + s)
    while i < len(toks):
        t = toks[i]
        if t in ('#declare', '#local'):
            j = i + 3
            pre = ''
            if toks[i+1] == 'deprecated':
                n_once = 1 if toks[i+2] == 'once' else 0
                pre = join(toks[i+1:i+3+n_once]) + ' '
                del toks[i+1:i+3+n_once]
            # expression extends to next directive at depth 0 (or ';' for plain values)
            d = 0; k = j
            while k < len(toks):
                u = toks[k]
                if u in ('{', '(', '['): d += 1
                elif u in ('}', ')', ']'): d -= 1
                if d == 0 and u.startswith('#'): break
                if d == 0 and u == ';': k += 1; break
                if d == 0 and u == '}' and not (k + 1 < len(toks) and toks[k+1] == 'texture'): k += 1; break
                k += 1
            expr = toks[j:k]
            headline = f'{t} {pre}{toks[i+1]} ='
            lines = block_lines(expr, 0)
            if len(lines) == 1 and len(headline) + 1 + len(lines[0]) + 2 * level <= WIDTH:
                emit(headline + ' ' + lines[0])
            else:
                emit(headline + ' ' + lines[0].strip() if lines[0].strip().endswith('{') else headline)
                rest = lines[1:] if lines[0].strip().endswith('{') else lines
                for l in rest:
                    emit(('  ' if not lines[0].strip().endswith('{') else '') + l if l.strip() else l)
            i = k
        elif t in ('#if', '#ifdef', '#ifndef', '#while', '#elseif', '#switch', '#case', '#range', '#for', '#macro'):
            if t in ('#elseif',): level -= 1
            # condition in parentheses
            d = 0; k = i + 1
            if t == '#macro': k += 1
            while k < len(toks):
                if toks[k] == '(': d += 1
                elif toks[k] == ')':
                    d -= 1
                    if d == 0: k += 1; break
                k += 1
            emit(join(toks[i:k]))
            level += 1; i = k
        elif t in ('#else',):
            level -= 1; emit(t); level += 1; i += 1
        elif t.startswith('#MACRO:'):
            emit('// MACRO ' + t[7:]); i += 1
        elif t == '#break':
            emit(t); i += 1
        elif t == '#end':
            level -= 1; emit(t); i += 1
        elif t in ('#version', '#default'):
            k = i
            while toks[k] != ';' and not (t == '#default' and toks[k] == '}'): k += 1
            emit(join(toks[i:k+1])); i = k + 1
        elif t in ('#include', '#debug', '#warning', '#error', '#undef'):
            emit(join(toks[i:i+2])); i += 2
        else:
            # free tokens (objects inside macros etc.) up to next directive
            k = i; d = 0
            while k < len(toks) and not (toks[k].startswith('#') and d == 0):
                if toks[k] in ('{',): d += 1
                if toks[k] in ('}',): d -= 1
                k += 1
                if d == 0 and toks[k-1] == '}': break
            for l in block_lines(toks[i:k], 0):
                emit(l)
            i = k
    return out

def drop_macros(toks):
    out = []; i = 0
    while i < len(toks):
        if toks[i] == '#macro':
            d = 0; k = i
            while True:
                if toks[k] in ('#macro','#if','#ifdef','#ifndef','#while','#for','#switch'): d += 1
                elif toks[k] == '#end':
                    d -= 1
                    if d == 0: break
                k += 1
            sig = join(toks[i+1:toks.index(')', i)+1])
            out.append('#MACRO:' + sig); i = k + 1
        else:
            out.append(toks[i]); i += 1
    return out

src = open(sys.argv[1], encoding='latin-1').read()
toks = norm(tokens(src))
toks = drop_macros(toks)
for l in layout(toks):
    print(l.rstrip())
