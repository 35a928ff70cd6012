#!/usr/bin/python3
"""Dictionary fuzzer for sphGeoFoam: mutate the shipped dictionaries, run the applications on
them, and report every run that crashes, hangs, runs out of memory or fails without a message.

Seeds are the dictionaries the suite ships (found by globbing, so a new tutorial is picked up):
every file in tutorials/**/system/ and tutorials/**/constant/ (nested cases such as
rectangularColumn/twoD, axisymmetricColumn/base, mkzCurves/simpleShear included) and
applications/utilities/*/*.example (soilElementTestDict.example). Each trial takes one seed,
applies one to three random mutations (lines, entries, tokens, braces, bytes, directives, deep
nesting, long words, truncation, extreme numbers), puts it into a fresh copy of its case in a
temporary folder (the case's coarsest resolution and a tiny endTime, except in the mutated file
itself), runs setParticles + sphGeoFoam (+ probeHistories for its own dictionary) or
soilElementTest under a per-process timeout and a memory limit, and classifies the outcome of the
first program that does not exit 0:

    ok      exit 0
    error   non-zero exit with a message ("error" in any case, or a file:line reference)
    vague   non-zero exit whose message is a bare C++ library text ("stod", "vector::_M_range_check")
            without file:line (counted, not a failure unless --fail-on-vague)
    slow    sphGeoFoam timed out but would end: a finite positive step and at most --max-steps
            steps to endTime, or a step at least 1e-3 of the unmutated case's (a huge endTime),
            or over 20 times the unmutated case's particles
    CRASH   killed by a signal (SIGSEGV, SIGABRT, ...) or exit code > 128
    HANG    timed out otherwise: no "Time = ... deltaT = ..." progress line, a zero or non-finite
            step, or a step below 1e-3 of the unmutated one with more than --max-steps to go;
            any other program that times out
    OOM     std::bad_alloc / length_error / "cannot allocate"; or timed out with more than half
            of --mem-limit resident, or above 512 MB and 1.5 times what it had at half the timeout
            (a runaway allocation)
    SILENT  non-zero exit with no message at all
    skipped the case fails unmutated, or a program is not built

CRASH, HANG, OOM and SILENT are failures: each one gets a reproducer folder (the pristine case
with the mutated file in place, the diff, the logs, info.txt, reproduce.sh, and for a crash the
backtrace of a rerun under gdb) and a line on stdout; the exit status is 1 when there was any, or
when a case fails unmutated (the baseline run of every case at the start: it also gives the
step and particle count the rules above compare with). A timeout that looks like HANG or OOM is
rerun once with --confirm-factor times the timeout before it is reported, so a loaded machine
does not give a false hang. Trial K of seed S is the same mutation on any machine (its random
numbers come from "S:K" alone), so `--seed S --replay K` reruns exactly one trial.

Usage
    tests/fuzz/fuzz.py [options]                  (Debian's /usr/bin/python3; needs the built
                                                  applications on PATH: source etc/bashrc)
    tests/fuzz/fuzz.py --time-limit 600           ten minutes of trials, random seed
    tests/fuzz/fuzz.py --seed 7 --trials 60 -j 2  60 trials of seed 7 on two cores
    tests/fuzz/fuzz.py --seed 7 --replay 17       rerun trial 17 of seed 7, keep its folder
    tests/fuzz/fuzz.py --replay p4                rerun pinned trial p4 (see --pinned)
    tests/fuzz/fuzz.py --seed 7 --show 17         print trial 17's mutation, run nothing
    tests/fuzz/fuzz.py --only 'granularColumn2D/*' --time-limit 120
    tests/fuzz/fuzz.py --list                     the seed corpus and the cases
    tests/fuzz/fuzz.py --input granularColumn2D/system/setParticlesDict=my.txt
                                                  one run with my.txt in place of that seed (a
                                                  hand-made or minimised reproducer)

Options
    --seed N            seed of the run (default: random, printed)
    --trials N          number of trials (default: unlimited, until --time-limit)
    --time-limit S      total wall-time budget in seconds (default 300); no trial starts after it
    --timeout S         per-process timeout in seconds (default 5)
    --confirm-factor F  rerun a timed-out trial with F x timeout before classifying it (default 3;
                        0: no rerun)
    --mem-limit MB      address-space limit of each process (default 3072)
    --max-steps N       the HANG rule's bound on the remaining steps (default 1e9)
    -j, --jobs N        trials in parallel (default 1)
    --out DIR           where reports go (default: a new /tmp/sgf-fuzz.XXXXXX; not inside the repository)
    --keep              keep every trial's folder (default: only failures' reproducers)
    --pinned            first run the fixed trials p0 ... p7 (the failures of issue 14: deep
                        nesting, deep #eval, maxCo 0, deltaT/maxDeltaT 1e-300, dx 1e-9,
                        #include "/dev/zero", a self-include); the CI run does
    --only GLOB         only seeds whose path (relative to tutorials/ or applications/utilities/)
                        matches GLOB, e.g. '*/controlDict' or 'stripFooting/*'; repeatable
    --bin-dir DIR       where setParticles, sphGeoFoam, soilElementTest are (default: PATH, then
                        platforms/linux64GccDPInt32Opt/bin)
    --fail-on-vague     count 'vague' messages as failures
    --no-baseline       skip the unmutated run of each case (it gives the step the HANG rule compares with)
    --no-backtrace      do not rerun a crash under gdb (backtrace.txt, the crashing function)
    --quiet             print failures and the summary only
"""

import argparse
import concurrent.futures
import difflib
import fnmatch
import json
import math
import os
import random
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
PLATFORM_BIN = REPO / 'platforms' / 'linux64GccDPInt32Opt' / 'bin'
FAILURES = ('CRASH', 'HANG', 'OOM', 'SILENT')
CLASSES = ('ok', 'error', 'vague', 'slow', 'CRASH', 'HANG', 'OOM', 'SILENT', 'skipped')

# ---------------------------------------------------------------------------------------------
# Cases: the tiny run of each tutorial case
# ---------------------------------------------------------------------------------------------

# The coarsest resolution of each case (from its Allrun: the coarsest spacing of -sweep, or the
# shipped one where that is already the coarsest), as substitutions applied to the case's files
# unless that file is the mutated one. A case that is not listed runs as shipped.
COARSE = {
    'granularColumn2D': {'system/setParticlesDict': [(r'(?m)^dx\s[^\n]*', 'dx 5;')]},    # -sweep 5 mm
    'rectangularColumn/threeD': {'system/setParticlesDict': [(r'(?m)^dx\s[^\n]*', 'dx 5;')]},  # -sweep 5 mm
    'rectangularColumn/twoD': {'system/setParticlesDict': [(r'(?m)^dx\s[^\n]*', 'dx 4;')]},    # -sweep 4 mm
    'cantileverBeam': {'system/resolution': [(r'(?m)^dx\s[^\n]*', 'dx 0.02;')]},        # -sweep 2 cm
    'axisymmetricColumn/base': {'system/column': [(r'(?m)^dx\s[^\n]*', 'dx  20;')]},    # -sweep 20 mm
    'stripFooting': {},               # dx 0.122 shipped: the coarsest of -sweep
    'vaneShear': {},                  # dx 0.01 shipped: the coarsest
    'mkzCurves/simpleShear': {},      # dx 0.005 shipped: 80 particles
    'mkzCurves': {'system/soilElementTestDict': [(r'stepsPerCycle\s+\d+', 'stepsPerCycle 200')]},
}
TINY_END_TIME = {'default': 2e-3}     # [s] of simulated time: a few to a few tens of steps

SKIP_DIRS = {'runs', 'cases', 'validation', 'postProcessing', 'polyMesh', 'lagrangian'}


class Case:
    """A case folder: the inputs to copy, what to run, and how to make its run tiny."""

    def __init__(self, name, files, kind, coarse):
        self.name = name          # e.g. 'rectangularColumn/twoD' or 'soilElementTest/example'
        self.files = files        # {relative path in the case: source path}
        self.kind = kind          # 'sph' (setParticles + sphGeoFoam) or 'element' (soilElementTest)
        self.coarse = coarse      # {relative path: [(regex, replacement)]}
        self.baseline = None      # the unmutated run: ok, deltaT (first step), particles, wall

    def programs(self, rel=None):
        """What a trial on the mutated file rel runs (probeHistories only for its own dictionary)."""
        if self.kind == 'element':
            return ['soilElementTest']
        return (['setParticles'] if 'system/setParticlesDict' in self.files else []) + ['sphGeoFoam'] + \
            (['probeHistories'] if rel in (None, 'system/probeHistoriesDict') and
             'system/probeHistoriesDict' in self.files else [])


def discover():
    """The seed corpus: [(label, case, relative path)] sorted by label, and the cases."""
    cases = {}
    tut = REPO / 'tutorials'
    for root, dirs, _ in os.walk(tut):
        dirs[:] = sorted(d for d in dirs if d not in SKIP_DIRS and not re.match(r'^[0-9.e+-]+$', d))
        r = Path(root)
        if not (r / 'system').is_dir():
            continue
        name = r.relative_to(tut).as_posix()
        files = {}
        for sub in ('system', 'constant'):
            if (r / sub).is_dir():
                for f in sorted((r / sub).rglob('*')):  # data in sub-folders too (constant/motions)
                    if f.is_file() and 'polyMesh' not in f.parts:
                        files[f.relative_to(r).as_posix()] = f
        if not files:
            continue
        kind = 'sph' if ('system/controlDict' in files and 'constant/cloudProperties' in files) else (
            'element' if 'system/soilElementTestDict' in files else None)
        if kind is None:
            continue
        cases[name] = Case(name, files, kind, COARSE.get(name, {}))
    for ex in sorted((REPO / 'applications' / 'utilities').glob('*/*.example')):
        stem = ex.name[:-len('.example')]
        if stem == 'soilElementTestDict':
            name = f'{ex.parent.name}/{ex.name}'
            cases[name] = Case(name, {'system/soilElementTestDict': ex}, 'element', {})
    corpus = []
    for name, c in sorted(cases.items()):
        for rel, src in c.files.items():
            label = f'{name}/{rel}' if not name.endswith('.example') else name
            corpus.append((label, c, rel))
    corpus.sort(key=lambda x: x[0])
    return corpus, cases


# ---------------------------------------------------------------------------------------------
# Mutations (bytes in, bytes out; rng is the trial's own random.Random)
# ---------------------------------------------------------------------------------------------

NUMBER = re.compile(rb'(?<![\w.$#])[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?(?![\w.])')
TOKEN = re.compile(rb'"[^"\n]*"|[{}()\[\];]|[^\s{}()\[\];"]+')
EXTREMES = [b'0', b'-0', b'-1', b'1e-300', b'1e300', b'nan', b'inf', b'-inf', b'2147483648',
            b'-2147483649', b'1e-30', b'1e-9', b'1e30', b'4294967296', b'9223372036854775808',
            b'123456789012345678901234567890123456789', b'1e309', b'1e-330', b'5e-324', b'NaN',
            b'-1e300', b'0.0', b'1e', b'1.2.3', b'0x10', b'+', b'-']
ODD_VALUES = [b'', b'yes', b'no', b'none', b'()', b'(1 2)', b'(0 0 0)', b'(nan nan nan)',
              b'{}', b'{ a 1; }', b'"string"', b'""', b'$undefinedVariable', b'${undefined}',
              b'$FOAM_CASE', b'$:a.b.c', b'#eval{ 1/0 }', b'table ()', b'table ((0 1))',
              b'table ((1 (0 0 0)) (0 (0 0 0)))', b'w' * 100000, b'(' + b'1 ' * 100000 + b')',
              b'#eval{ round(1e300) }', b'#eval{ -round(1e300) }', b'#eval{ sqrt(-1) }', b'#eval{ 1e308*10 }',
              b'#eval{ 0/0 }', b'#eval{ 2147483647 + 1 }', b'#eval{ 1e-320 }']
SPECIAL_LINES = [b'$undefined', b'$undefined;', b'fuzz $undefined;', b'fuzz ${undefined};',
                 b'#include "nonexistent"', b'#includeIfPresent "nonexistent"', b'#include ""',
                 b'#include "/dev/zero"', b'#include "/"', b'#include "."', b'#include',
                 b'#includeEtc "caseDicts/setConstraintTypes"', b'#remove', b'#remove (',
                 b'#remove FoamFile', b'#inputMode overwrite', b'#unknownDirective',
                 b'#eval{ 1/0 }', b'fuzz #eval{ 1/0 };', b'fuzz #eval{ sqrt(-1) };',
                 b'fuzz #eval{ log(0) };', b'fuzz #eval{ 1e308*1e308 };', b'fuzz #eval{ round(1e300) };',
                 b'fuzz #eval{ 1 + };', b'fuzz #eval{ $undefined };', b'fuzz #eval{ pow(10, 400) };',
                 b'fuzz #eval{', b'fuzz #eval "', b'fuzz #eval{ 1 }', b'fuzz "unterminated;',
                 b'/* unterminated comment', b'fuzz ( ( ( ;', b'fuzz $fuzz;', b'fuzz { $fuzz }',
                 b'$FoamFile', b'FoamFile { }', b'{', b'}', b'(', b')', b';;;;', b'fuzz 1 2 3 ( 4 ;']


def _fallback(fn, data, rng, ctx):
    """Another mutation, where this one has nothing to work on."""
    data, d = fn(data, rng, ctx)
    return data, f'(instead: {fn.__name__[2:]}) {d}'


def _pos_line_start(data, rng):
    starts = [0] + [m.end() for m in re.finditer(rb'\n', data)]
    return rng.choice(starts)


def entry_spans(data):
    """(start, end) of every entry 'key ... ;' or 'key { ... }', at any depth (comments and
    strings skipped)."""
    spans, stack = [], []          # stack: entry start of each open '{'
    start, paren, i, n = None, 0, 0, len(data)
    while i < n:
        c = data[i:i + 1]
        if data.startswith(b'//', i):
            j = data.find(b'\n', i)
            i = n if j < 0 else j
            continue
        if data.startswith(b'/*', i):
            j = data.find(b'*/', i + 2)
            i = n if j < 0 else j + 2
            continue
        if c == b'"':
            j = data.find(b'"', i + 1)
            if start is None:
                start = i
            i = n if j < 0 else j + 1
            continue
        if c.isspace():
            i += 1
            continue
        if start is None and c not in (b'}', b';'):
            start = i
        if c == b'(':
            paren += 1
        elif c == b')':
            paren = max(0, paren - 1)
        elif c == b';' and paren == 0:
            if start is not None:
                spans.append((start, i + 1))
            start = None
        elif c == b'{' and paren == 0:
            stack.append(start if start is not None else i)
            start = None
        elif c == b'}' and paren == 0:
            if stack:
                spans.append((stack.pop(), i + 1))
            start = None
        i += 1
    out = []
    for s, e in spans:   # take the rest of the line along when only blanks follow
        m = re.match(rb'[ \t]*\n', data[e:])
        out.append((s, e + (m.end() if m else 0)))
    return out


def short(b, n=60):
    s = b.decode('latin-1')
    s = s if len(s) <= n else s[:n // 2] + f'...[{len(s)} chars]...' + s[-n // 4:]
    return ascii(s)[1:-1]


def m_delete_line(data, rng, ctx):
    lines = data.splitlines(keepends=True)
    if not lines:
        return data, 'delete line (empty file)'
    k = rng.randrange(len(lines))
    return b''.join(lines[:k] + lines[k + 1:]), f'delete line {k + 1}: {short(lines[k].rstrip())}'


def m_duplicate_line(data, rng, ctx):
    lines = data.splitlines(keepends=True)
    if not lines:
        return data, 'duplicate line (empty file)'
    k = rng.randrange(len(lines))
    line = lines[k] if lines[k].endswith(b'\n') else lines[k] + b'\n'
    return b''.join(lines[:k + 1] + [line] + lines[k + 1:]), f'duplicate line {k + 1}: {short(lines[k].rstrip())}'


def m_delete_entry(data, rng, ctx):
    spans = entry_spans(data)
    if not spans:
        return _fallback(m_delete_line, data, rng, ctx)
    s, e = rng.choice(spans)
    return data[:s] + data[e:], f'delete entry at byte {s}: {short(data[s:e].strip())}'


def m_duplicate_entry(data, rng, ctx):
    spans = entry_spans(data)
    if not spans:
        return _fallback(m_duplicate_line, data, rng, ctx)
    s, e = rng.choice(spans)
    piece = data[s:e] if data[s:e].endswith(b'\n') else data[s:e] + b'\n'
    return data[:e] + piece + data[e:], f'duplicate entry at byte {s}: {short(data[s:e].strip())}'


def m_delete_token(data, rng, ctx):
    toks = list(TOKEN.finditer(data))
    if not toks:
        return data, 'delete token (no token)'
    t = rng.choice(toks)
    return data[:t.start()] + data[t.end():], f'delete token at byte {t.start()}: {short(t.group())}'


def m_punct(data, rng, ctx):
    pos = [m.start() for m in re.finditer(rb'[{}();]', data)]
    op = rng.choice(['delete', 'replace', 'swap', 'insert'])
    if op == 'insert' or not pos:
        p = rng.randrange(len(data) + 1)
        ch = rng.choice([b'{', b'}', b'(', b')', b';'])
        return data[:p] + ch + data[p:], f'insert {ch.decode()} at byte {p}'
    p = rng.choice(pos)
    ch = data[p:p + 1]
    if op == 'delete':
        return data[:p] + data[p + 1:], f'delete {ch.decode()} at byte {p}'
    if op == 'replace':
        new = rng.choice([c for c in (b'{', b'}', b'(', b')', b';') if c != ch])
        return data[:p] + new + data[p + 1:], f'replace {ch.decode()} by {new.decode()} at byte {p}'
    q = rng.choice(pos)
    a, b = sorted((p, q))
    if a == b:
        return data[:p] + data[p + 1:], f'delete {ch.decode()} at byte {p}'
    buf = bytearray(data)
    buf[a], buf[b] = buf[b], buf[a]
    return bytes(buf), f'swap {chr(data[a])} (byte {a}) and {chr(data[b])} (byte {b})'


def m_random_bytes(data, rng, ctx):
    palette = [b'\x00', b'\x01', b'\x07', b'\x08', b'\x1b', b'\x7f', b'\xff', b'\xfe', b'\x80',
               b'\xc3\x28', b'\xc0\xaf', b'\xed\xa0\x80', b'\xef\xbb\xbf', b'\r', b'\t', b'\x0c', b'\\',
               b'"', b"'", b'$', b'#', b'/', b'*', b'[', b']', b',']
    k = rng.choice([1, 1, 2, 4, 16])
    chunk = b''.join(rng.choice(palette) if rng.random() < 0.6 else bytes([rng.randrange(256)])
                     for _ in range(k))
    p = rng.randrange(len(data) + 1)
    if rng.random() < 0.3 and p < len(data):
        return data[:p] + chunk + data[p + len(chunk):], f'overwrite bytes at {p} with {short(chunk)}'
    return data[:p] + chunk + data[p:], f'insert bytes at {p}: {short(chunk)}'


def m_truncate(data, rng, ctx):
    p = rng.randrange(len(data) + 1)
    return data[:p], f'truncate at byte {p} of {len(data)}'


def deep_special(rng, ctx):
    n = rng.choice([1000, 6000, 6000, 20000])
    kind = rng.choice(['dict', 'dict', 'list', 'eval', 'word', 'string', 'number', 'include-self'])
    if kind == 'dict':
        return b'a{' * n + b'}' * n, f"deep nesting 'a{{'*{n}+'}}'*{n}"
    if kind == 'list':
        return b'fuzz ' + b'(' * n + b')' * n + b';', f"deep list 'fuzz '+'('*{n}+')'*{n}+';'"
    if kind == 'eval':
        n = rng.choice([1000, 6000, 100000])
        return b'fuzz #eval{ ' + b'(' * n + b'1' + b')' * n + b' };', f"#eval{{ '('*{n} 1 ')'*{n} }}"
    if kind == 'word':
        n = rng.choice([10**4, 10**6])
        return b'w' * n + b' 1;', f"long keyword 'w'*{n}"
    if kind == 'string':
        n = rng.choice([10**4, 10**6])
        return b'fuzz "' + b's' * n + b'";', f"long string of {n} chars"
    if kind == 'number':
        n = rng.choice([400, 10**5])
        return b'fuzz ' + b'9' * n + b';', f"number of {n} digits"
    name = ctx['rel'].split('/')[-1]
    return f'#include "{name}"'.encode(), f'self-include #include "{name}"'


def m_special(data, rng, ctx):
    if rng.random() < 0.35:
        text, what = deep_special(rng, ctx)
    else:
        text = rng.choice(SPECIAL_LINES)
        what = short(text)
    p = _pos_line_start(data, rng) if rng.random() < 0.8 else rng.randrange(len(data) + 1)
    return data[:p] + text + b'\n' + data[p:], f'insert at byte {p}: {what}'


def m_number(data, rng, ctx):
    nums = list(NUMBER.finditer(data))
    new = rng.choice(EXTREMES)
    if not nums:
        return _fallback(m_special, data, rng, ctx)
    m = rng.choice(nums)
    if rng.random() < 0.2:   # every number of that line
        ls = data.rfind(b'\n', 0, m.start()) + 1
        le = data.find(b'\n', m.end())
        le = len(data) if le < 0 else le
        line = NUMBER.sub(lambda _: new, data[ls:le])
        return data[:ls] + line + data[le:], f'numbers of line "{short(data[ls:le].strip())}" -> {new.decode()}'
    line_start = data.rfind(b'\n', 0, m.start()) + 1
    ctxt = data[line_start:m.start()].strip()[-30:]
    return (data[:m.start()] + new + data[m.end():],
            f'number {m.group().decode()} at byte {m.start()} ("{short(ctxt)} ...") -> {new.decode()}')


def m_value(data, rng, ctx):
    """Replace the value of a 'key value;' entry by an odd one."""
    spans = [(s, e) for s, e in entry_spans(data) if not data[s:e].rstrip().endswith(b'}')]
    if not spans:
        return _fallback(m_special, data, rng, ctx)
    s, e = rng.choice(spans)
    m = re.match(rb'(\S+)(\s+)(.*?);', data[s:e], re.S)
    if not m:
        return _fallback(m_delete_token, data, rng, ctx)
    new = rng.choice(ODD_VALUES + EXTREMES[:8])
    a, b = s + m.start(3), s + m.end(3)
    return data[:a] + new + data[b:], f'value of {short(m.group(1))} ({short(m.group(3))}) -> {short(new)}'


MUTATIONS = [(m_delete_line, 7), (m_delete_entry, 8), (m_duplicate_line, 4), (m_duplicate_entry, 5),
             (m_delete_token, 6), (m_punct, 10), (m_random_bytes, 6), (m_special, 14),
             (m_truncate, 4), (m_number, 18), (m_value, 8)]


def _sub(pattern, repl):
    return lambda b: re.sub(pattern, repl, b, count=1, flags=re.M)


# Fixed mutations, run first with --pinned (trials p0, p1, ...): the failures of issue 14, so that
# a bounded run checks each of them whatever its random trials draw.
PINNED = [
    ('granularColumn2D/constant/cloudProperties', "deep nesting 'a{'*6000+'}'*6000 at the end",
     lambda b: b + b'\n' + b'a{' * 6000 + b'}' * 6000 + b'\n'),
    ('granularColumn2D/system/setParticlesDict', "particleSpacing #eval{ '('*100000 $dx ')'*100000 }",
     _sub(rb'^particleSpacing .*$', b'particleSpacing #eval{ ' + b'(' * 100000 + b'$dx' + b')' * 100000 + b' };')),
    ('granularColumn2D/system/controlDict', 'maxCo 0', _sub(rb'^maxCo .*$', b'maxCo 0;')),
    ('granularColumn2D/system/controlDict', 'deltaT 1e-300 with adjustTimeStep no',
     lambda b: _sub(rb'^adjustTimeStep .*$', b'adjustTimeStep no;')(_sub(rb'^deltaT .*$', b'deltaT 1e-300;')(b))),
    ('granularColumn2D/system/controlDict', 'maxDeltaT 1e-300', _sub(rb'^maxDeltaT .*$', b'maxDeltaT 1e-300;')),
    ('granularColumn2D/system/setParticlesDict', 'dx 1e-9', _sub(rb'^dx .*$', b'dx 1e-9;')),
    ('granularColumn2D/system/setParticlesDict', '#include "/dev/zero"',
     lambda b: b + b'\n#include "/dev/zero"\n'),
    ('granularColumn2D/constant/cloudProperties', 'self-include #include "cloudProperties"',
     lambda b: b + b'\n#include "cloudProperties"\n'),
]


def trial_name(k):
    return f'{k:05d}' if isinstance(k, int) else str(k)


def make_trial(corpus, seed, k):
    """Trial k of seed (k an int, or 'p<N>' for PINNED[N]): (label, case, rel, original bytes,
    mutated bytes, [descriptions])."""
    if isinstance(k, str):
        label, what, fn = PINNED[int(k[1:])]
        _, case, rel = next(c for c in corpus if c[0] == label)
        orig = case.files[rel].read_bytes()
        return label, case, rel, orig, fn(orig), [f'pinned: {what}']
    rng = random.Random(f'sgf-fuzz:{seed}:{k}')
    label, case, rel = corpus[rng.randrange(len(corpus))]
    orig = case.files[rel].read_bytes()
    data, descs = orig, []
    for _ in range(rng.choices([1, 2, 3], [6, 3, 1])[0]):
        fn = rng.choices([m for m, _ in MUTATIONS], [w for _, w in MUTATIONS])[0]
        data, d = fn(data, rng, {'rel': rel})
        descs.append(f'{fn.__name__[2:]}: {d}')
    return label, case, rel, orig, data, descs


# ---------------------------------------------------------------------------------------------
# Running
# ---------------------------------------------------------------------------------------------

def prepare(case, rel, data, folder):
    """Copy the case into folder, the mutated file in place, coarse and tiny everywhere else."""
    folder.mkdir(parents=True, exist_ok=True)
    for r, src in case.files.items():
        dst = folder / r
        dst.parent.mkdir(parents=True, exist_ok=True)
        if r == rel:
            dst.write_bytes(data)
            continue
        text = src.read_bytes()
        for rx, rep in case.coarse.get(r, []):
            text = re.sub(rx.encode(), rep.encode(), text)
        if case.kind == 'sph' and r == 'system/controlDict':
            end = TINY_END_TIME.get(case.name, TINY_END_TIME['default'])
            line = f'endTime {end:g};'.encode()
            text, n = re.subn(rb'(?m)^endTime\s[^\n]*', line, text)
            if n == 0:   # endTime comes from an #include: a literal after it overrides it
                text = text.rstrip(b'\n') + b'\n\n' + line + b'  // sgf fuzz: tiny run\n'
        dst.write_bytes(text)


def peak_kb(pid):
    """The peak resident memory of a running process [kB] (0 once it is gone)."""
    try:
        with open(f'/proc/{pid}/status') as f:
            for line in f:
                if line.startswith('VmHWM:'):
                    return int(line.split()[1])
    except OSError:
        pass
    return 0


def run_process(exe, cwd, timeout, mem_mb, log):
    """Run exe (a path, or an argv list) in cwd under the limits: (returncode or None on timeout,
    wall, peak RSS kB, peak RSS kB at half the timeout)."""
    limits = (f'ulimit -c 0; ulimit -v {mem_mb * 1024}; ulimit -f {512 * 1024 * 2}; '
              'ulimit -s 8192 2>/dev/null; exec "$0" "$@"')
    env = {k: v for k, v in os.environ.items() if k not in ('FOAM_CASE',)}
    env.update(OMP_NUM_THREADS='1', LC_ALL='C')
    t0 = time.monotonic()
    with open(log, 'wb') as out:
        argv = [exe] if isinstance(exe, str) else list(exe)
        p = subprocess.Popen(['/bin/sh', '-c', limits] + argv, cwd=cwd, stdin=subprocess.DEVNULL,
                             stdout=out, stderr=subprocess.STDOUT, env=env, start_new_session=True)
        peak, half, rc = 0, None, None
        while True:
            try:
                rc = p.wait(timeout=0.05)
                break
            except subprocess.TimeoutExpired:
                peak = max(peak, peak_kb(p.pid))
                if half is None and time.monotonic() - t0 > timeout / 2:
                    half = peak
                if time.monotonic() - t0 > timeout:
                    try:
                        os.killpg(p.pid, signal.SIGKILL)
                    except ProcessLookupError:
                        pass
                    p.wait()
                    rc = None
                    break
    return rc, time.monotonic() - t0, peak, half or peak


def read_log(path, limit=4 << 20):
    with open(path, 'rb') as f:
        data = f.read(limit + 1)
        if len(data) > limit:
            f.seek(-limit // 2, os.SEEK_END)
            data = data[:limit // 2] + b'\n[...]\n' + f.read()
    return data.decode('utf-8', 'replace')


PROGRESS = re.compile(r'^Time = (\S+)\s+deltaT = (\S+)', re.M)
CLOUD = re.compile(r'^Cloud soil: (\d+) particles, (\d+) wall particles', re.M)
CREATE = re.compile(r'^Create time: starting from (\S+), endTime (\S+)', re.M)
OOM_TEXT = re.compile(r'bad_alloc|bad_array_new_length|length_error|cannot create std::vector larger|'
                      r'[Cc]annot allocate memory|[Oo]ut of memory|max_size\(\)')
ERROR_TEXT = re.compile(r'(?i)error')
FILE_LINE = re.compile(r'[\w./-]+:\d+\b')
LIB_TEXT = re.compile(r'^(std::\w+|sto[dfilu]+l?|vector::\S+|basic_string::\S+|map::at|unordered_map::at|'
                      r'_M_\w+|bitset::\S+|array::at|deque::\S+|__n .*|(std::)?(invalid_argument|'
                      r'out_of_range|logic_error|runtime_error|range_error|overflow_error))\b')


def fnum(s):
    try:
        return float(s)
    except (TypeError, ValueError):
        return float('nan')


def fatal_message(text):
    """The first line of the message after '--> FOAM FATAL ... ERROR:'."""
    m = re.search(r'FOAM FATAL (?:IO )?ERROR:\s*\n(.*)', text)
    return m.group(1).strip() if m else None


def classify(prog, rc, wall, peak, half, log_text, mem_mb, case, max_steps):
    """(class, detail, kind) of one process run; peak, half: resident kB at the end and at half
    the timeout; kind: the short reason that groups failures into distinct kinds."""
    mb = lambda kb: f'{kb // 1024} MB'
    if rc is None:
        if peak > mem_mb * 1024 // 2 or (peak > 512 * 1024 and peak > 1.5 * half):
            return ('OOM', f'timed out after {wall:.1f} s with {mb(peak)} resident, {mb(half)} at half time',
                    'runaway allocation (timed out, memory growing)')
        if prog != 'sphGeoFoam':
            return 'HANG', f'timed out after {wall:.1f} s ({mb(peak)} resident)', 'timed out'
        prog_lines = PROGRESS.findall(log_text)
        cm = CREATE.search(log_text)
        end = fnum(cm.group(2)) if cm else float('nan')
        cl = CLOUD.search(log_text)
        n_base = (case.baseline or {}).get('particles')
        if cl and n_base and int(cl.group(1)) + int(cl.group(2)) > 20 * n_base:
            return 'slow', f'timed out with {int(cl.group(1)) + int(cl.group(2))} particles (unmutated {n_base})', \
                'large case'
        if not prog_lines:
            where = 'before the time loop' if 'Starting time loop' not in log_text else 'in the first time step'
            return 'HANG', f'timed out after {wall:.1f} s {where} (no "Time = " progress line)', \
                f'timed out {where}'
        t, dt = fnum(prog_lines[-1][0]), fnum(prog_lines[-1][1])
        if not (math.isfinite(dt) and dt > 0):
            return 'HANG', f'timed out: deltaT = {prog_lines[-1][1]}, time cannot advance', \
                'deltaT zero or not finite'
        remaining = (end - t) / dt if math.isfinite(end) else float('inf')
        base_dt = (case.baseline or {}).get('deltaT')
        if remaining <= max_steps:
            return 'slow', f'timed out at Time = {prog_lines[-1][0]} of {end:g}, deltaT {dt:.3g}: ' \
                           f'{remaining:.3g} steps to go', 'long run'
        if base_dt and dt >= 1e-3 * base_dt:
            return 'slow', f'timed out at Time = {prog_lines[-1][0]}: endTime {end:.3g} with a normal ' \
                           f'deltaT {dt:.3g} (unmutated {base_dt:.3g})', 'huge endTime'
        return 'HANG', f'timed out at Time = {prog_lines[-1][0]}: deltaT {dt:.3g}' + \
                       (f' (unmutated {base_dt:.3g})' if base_dt else '') + \
                       f', {remaining:.3g} steps to endTime {end:g}', \
            f'deltaT too small to reach endTime (> {max_steps:.0e} steps)'
    if rc == 0:
        return 'ok', '', ''
    if rc < 0 or rc > 128:
        s = -rc if rc < 0 else rc - 128
        name = signal.Signals(s).name if s in signal.Signals._value2member_map_ else f'signal {s}'
        oom = OOM_TEXT.search(log_text)
        if oom:
            return 'OOM', f'{name} after {oom.group()} ({mb(peak)} resident)', f'{oom.group()} ({name})'
        if s == signal.SIGKILL:
            return 'OOM', f'SIGKILL, not from the timeout: the kernel OOM killer? ({mb(peak)} resident)', 'SIGKILL'
        last = [l for l in log_text.strip().splitlines() if l.strip()][-1:] or ['(no output)']
        return 'CRASH', name + (f' (exit code {rc})' if rc > 0 else '') + f'; output ends: {last[0][:100]}', name
    fatal = fatal_message(log_text)
    oom = OOM_TEXT.search(fatal or '') or (OOM_TEXT.search(log_text) if fatal is None else None)
    if oom:
        return 'OOM', f'exit {rc}: {(fatal or oom.group())[:120]} ({mb(peak)} resident)', oom.group()
    if fatal is not None:
        if LIB_TEXT.match(fatal) and not FILE_LINE.search(fatal):
            return 'vague', f'exit {rc}: bare library message "{fatal[:100]}"', LIB_TEXT.match(fatal).group()
        return 'error', f'exit {rc}: {fatal[:120]}', ''
    said = [l for l in log_text.splitlines() if ERROR_TEXT.search(l) or FILE_LINE.search(l)]
    if said:
        return 'error', f'exit {rc}: {said[0][:120]}', ''
    return 'SILENT', f'exit {rc} with no message' + (f' (output ends "{log_text.strip()[-80:]}")'
                                                     if log_text.strip() else ' (no output at all)'), f'exit {rc}'
class Runner:
    def __init__(self, args, bins):
        self.args = args
        self.bins = bins

    def run_case(self, case, progs, folder, timeout):
        """Run progs in the case folder, up to the first that fails: [{prog, cls, detail, kind, rc,
        wall, peak_kb, log}]."""
        steps = []
        for prog in progs:
            log = folder / f'log.{prog}'
            rc, wall, peak, half = run_process(self.bins[prog], folder, timeout, self.args.mem_limit, log)
            cls, detail, kind = classify(prog, rc, wall, peak, half, read_log(log), self.args.mem_limit, case,
                                         self.args.max_steps)
            steps.append(dict(prog=prog, cls=cls, detail=detail, kind=kind, rc=rc, wall=wall, peak_kb=peak,
                              log=log.name))
            if cls != 'ok':
                break
        return steps


# ---------------------------------------------------------------------------------------------
# Reports
# ---------------------------------------------------------------------------------------------

def write_reproducer(dest, trial, label, case, rel, orig, data, descs, steps, args, bins, cls, rerun_timeout):
    replay = replay_command(args, trial) if not args.input else \
        f"tests/fuzz/fuzz.py --input '{label}={dest}/{Path(rel).name}.mutated'"
    dest.mkdir(parents=True, exist_ok=True)
    prepare(case, rel, data, dest / 'case')
    (dest / (Path(rel).name + '.mutated')).write_bytes(data)
    a = orig.decode('latin-1').splitlines(keepends=True)
    b = data.decode('latin-1').splitlines(keepends=True)
    diff = ''.join(difflib.unified_diff(a, b, f'original/{rel}', f'mutated/{rel}', n=2))
    if len(diff) > 200000:
        diff = diff[:100000] + '\n[... diff cut ...]\n' + diff[-20000:]
    (dest / 'mutation.diff').write_text(diff, encoding='latin-1')
    progs = [s['prog'] for s in steps]
    lim = f'ulimit -c 0; ulimit -v {args.mem_limit * 1024}; ulimit -s 8192'
    cmds = ' &&\n    '.join(f'run {p}' for p in progs)
    t = max(60, int(rerun_timeout * 4))
    (dest / 'reproduce.sh').write_text(f'''#!/bin/bash
# Reproduce fuzz trial {trial} (seed {args.seed}): {case.name}, mutated {rel}; found {cls}.
#   ./reproduce.sh [TIMEOUT_S]   (default {t} s; the fuzz run used {rerun_timeout:g} s)
# Runs in a scratch copy of case/; prints where. Needs the applications: bin below, or PATH.
bin=${{SGF_BIN:-{bins[progs[0]].rsplit('/', 1)[0]}}}
[ -x "$bin/{progs[0]}" ] || bin=$(dirname "$(command -v {progs[0]})")
t=${{1:-{t}}}
d=$(mktemp -d /tmp/sgf-fuzz-repro.XXXXXX) && cp -r "$(cd "$(dirname "$0")" && pwd)/case/." "$d/" && cd "$d" || exit 1
echo "case copy: $d (timeout $t s per program)"
run() {{  # the limits of the fuzz run: no core, {args.mem_limit} MB of address space, 8 MB stack, 1 thread
    (unset FOAM_CASE; export OMP_NUM_THREADS=1 LC_ALL=C; {lim}; exec timeout -s KILL "$t" "$bin/$1") > log.$1 2>&1
    rc=$?
    case $rc in 137) m=' (SIGKILL: the timeout)' ;; 1[3-9][0-9]|2[0-5][0-9]) m=" (signal $((rc - 128)))" ;; *) m= ;; esac
    echo "== $1: exit status $rc$m"
    tail -12 log.$1 | cut -c1-300
    return $rc
}}
{cmds}
''')
    (dest / 'reproduce.sh').chmod(0o755)
    for s in steps:
        src = Path(s['folder']) / s['log']
        if src.exists():
            shutil.copy(src, dest / s['log'])
    info = dict(trial=trial, seed=args.seed, case=case.name, file=rel, mutations=descs, cls=cls,
                steps=[{k: v for k, v in s.items() if k != 'folder'} for s in steps],
                commands=[f'{bins[p]}' for p in progs], timeout_s=rerun_timeout,
                mem_limit_mb=args.mem_limit, only=args.only,
                replay=replay)
    (dest / 'info.json').write_text(json.dumps(info, indent=1))
    lines = [f'trial {trial} of seed {args.seed}: {cls}' if not args.input else f'given input: {cls}',
             f'case      tutorials/{case.name}' if not case.name.endswith('.example') else f'case      {case.name}',
             f'file      {rel}', 'mutations'] + [f'  {d}' for d in descs] + ['steps'] + \
            [f'  {s["prog"]}: {s["cls"]} {s["detail"]} (rc {s["rc"]}, {s["wall"]:.2f} s, {s["peak_kb"] // 1024} MB)'
             for s in steps] + [f'commands  cd case && {" && ".join(progs)}   (OMP_NUM_THREADS=1, '
                                f'ulimit -v {args.mem_limit * 1024}, timeout {rerun_timeout:g} s)',
                                f'reproduce {dest}/reproduce.sh', f'replay    {replay}']
    (dest / 'info.txt').write_text('\n'.join(lines) + '\n')


GDB_FRAME = re.compile(r'^#(\d+)\s+(?:0x[0-9a-f]+ in )?(.+?) \(', re.M)


def backtrace(case, rel, data, steps, bins, args, dest):
    """Rerun the crashing program under gdb (same limits, a scratch copy of the case): writes
    dest/backtrace.txt, returns the innermost sgf:: function or None."""
    gdb = shutil.which('gdb')
    if not gdb:
        return None
    with tempfile.TemporaryDirectory(prefix='sgf-fuzz-bt.') as tmp:
        tmp = Path(tmp)
        prepare(case, rel, data, tmp)
        for s in steps[:-1]:
            run_process(bins[s['prog']], tmp, 60, args.mem_limit, tmp / f'log.{s["prog"]}')
        log = dest / 'backtrace.txt'
        run_process([gdb, '-nx', '-batch', '-ex', 'set pagination off', '-ex', 'set print frame-arguments none',
                     '-ex', 'run', '-ex', 'bt 16', '--args', bins[steps[-1]['prog']]],
                    tmp, 120, args.mem_limit, log)
    text = read_log(log, 1 << 20).replace('(anonymous namespace)', '{anon}')
    for _, name in GDB_FRAME.findall(text[text.find('received signal'):] if 'received signal' in text else ''):
        if 'sgf::' in name:
            return name.replace('{anon}::', '')[-90:]
    return None


def replay_command(args, trial):
    only = ''.join(f" --only '{g}'" for g in (args.only or []))
    return f'tests/fuzz/fuzz.py --seed {args.seed}{only} --replay {trial} --timeout {args.timeout:g}'


def signature(res):
    """What makes two failures the same kind: class, program, reason (the signal and, from the
    backtrace, the innermost sgf:: function)."""
    s = res['steps'][-1]
    where = f' in {res["frame"]}' if res.get('frame') else ''
    return f'{res["cls"]:6s} {s["prog"]}: {s["kind"]}{where}'


# ---------------------------------------------------------------------------------------------
# Main
# ---------------------------------------------------------------------------------------------

def find_bins(args, needed):
    bins = {}
    for p in needed:
        cands = []
        if args.bin_dir:
            cands.append(Path(args.bin_dir) / p)
        w = shutil.which(p)
        if w:
            cands.append(Path(w))
        cands.append(PLATFORM_BIN / p)
        for c in cands:
            if c.is_file() and os.access(c, os.X_OK):
                bins[p] = str(c.resolve())
                break
    return bins


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog='See the Usage block at the top of tests/fuzz/fuzz.py and tests/fuzz/README.md.')
    ap.add_argument('--seed', type=int, default=None)
    ap.add_argument('--trials', type=int, default=None)
    ap.add_argument('--time-limit', type=float, default=300)
    ap.add_argument('--timeout', type=float, default=5)
    ap.add_argument('--confirm-factor', type=float, default=3)
    ap.add_argument('--mem-limit', type=int, default=3072)
    ap.add_argument('--max-steps', type=float, default=1e9)
    ap.add_argument('-j', '--jobs', type=int, default=1)
    ap.add_argument('--out')
    ap.add_argument('--keep', action='store_true')
    ap.add_argument('--only', action='append')
    ap.add_argument('--bin-dir')
    ap.add_argument('--fail-on-vague', action='store_true')
    ap.add_argument('--no-baseline', action='store_true')
    ap.add_argument('--no-backtrace', action='store_true')
    ap.add_argument('--quiet', action='store_true')
    ap.add_argument('--replay', metavar='K')
    ap.add_argument('--pinned', action='store_true')
    ap.add_argument('--show', metavar='K')
    ap.add_argument('--list', action='store_true')
    ap.add_argument('--input', metavar='LABEL=FILE')
    args = ap.parse_args(argv)
    if args.seed is None:
        args.seed = random.SystemRandom().randrange(1, 10**6)

    corpus, cases = discover()
    full_corpus = corpus
    if args.replay is not None:
        args.replay = int(args.replay) if args.replay.isdigit() else args.replay
        if isinstance(args.replay, str) and not re.fullmatch(rf'p[0-{len(PINNED) - 1}]', args.replay):
            print(f'fuzz: --replay K: a trial number or p0 ... p{len(PINNED) - 1}', file=sys.stderr)
            return 2
    if args.only:
        corpus = [c for c in corpus if any(fnmatch.fnmatch(c[0], g) for g in args.only)]
    if not corpus:
        print('fuzz: no seed dictionary matches --only', file=sys.stderr)
        return 2
    if args.list:
        for name, c in sorted(cases.items()):
            print(f'case {name}: {c.kind}, runs {" + ".join(c.programs())}; coarse: '
                  f'{ {k: [r for _, r in v] for k, v in c.coarse.items()} or "as shipped"}')
        print(f'{len(corpus)} seeds:')
        for label, _, _ in corpus:
            print('  ' + label)
        return 0
    if args.show is not None:
        k = int(args.show) if args.show.isdigit() else args.show
        label, case, rel, orig, data, descs = make_trial(full_corpus if isinstance(k, str) else corpus, args.seed, k)
        print(f'trial {args.show} of seed {args.seed}: {label}')
        for d in descs:
            print('  ' + d)
        a = orig.decode('latin-1').splitlines(keepends=True)
        b = data.decode('latin-1').splitlines(keepends=True)
        for line in difflib.unified_diff(a, b, 'original', 'mutated', n=1):
            sys.stdout.write(short(line.encode('latin-1'), 300) + '\n' if len(line) > 300 else line)
        return 0

    needed = sorted({p for _, c, _ in full_corpus for p in c.programs()})
    bins = find_bins(args, needed)
    missing = [p for p in needed if p not in bins]
    if missing:
        print(f'fuzz: not built (or not on PATH): {", ".join(missing)}; the trials that need them are skipped')
        if not any(all(p in bins for p in c[1].programs(c[2])) for c in corpus):
            return 77

    if args.out:
        out = Path(args.out).resolve()
        if out == REPO or REPO in out.parents:
            print(f'fuzz: --out {out} is inside the repository; use a folder outside it', file=sys.stderr)
            return 2
        out.mkdir(parents=True, exist_ok=True)
    else:
        out = Path(tempfile.mkdtemp(prefix='sgf-fuzz.'))
    work = out / 'trials'
    work.mkdir(exist_ok=True)
    runner = Runner(args, bins)
    t_start = time.monotonic()
    say = (lambda *a: None) if args.quiet else (lambda *a: print(*a, flush=True))
    print(f'fuzz: seed {args.seed}, {len(corpus)} seeds, timeout {args.timeout:g} s, memory '
          f'{args.mem_limit} MB, reports in {out}', flush=True)
    for p in needed:
        if p in bins:
            say(f'  {p}: {bins[p]}')

    # baseline: each case unmutated (tiny run); gives the step the HANG rule compares with
    baseline_bad = []
    if not args.no_baseline:
        if args.input:
            todo = {c.name for l, c, _ in corpus if l == args.input.partition('=')[0]}
        elif args.replay is not None:
            todo = {make_trial(full_corpus if isinstance(args.replay, str) else corpus, args.seed,
                               args.replay)[1].name}
        else:
            todo = {c.name for _, c, _ in corpus}
            if args.pinned:
                todo |= {next(c for c in full_corpus if c[0] == lbl)[1].name for lbl, _, _ in PINNED}
        for name in sorted(todo):
            case = cases[name]
            folder = work / ('baseline-' + name.replace('/', '_'))
            prepare(case, None, None, folder)
            steps = runner.run_case(case, [p for p in case.programs() if p in bins], folder,
                                    max(args.timeout * 4, 20))
            ok = steps[-1]['cls'] == 'ok'
            solver = folder / 'log.sphGeoFoam'
            text = read_log(solver) if solver.exists() else ''
            pl, cl = PROGRESS.findall(text), CLOUD.search(text)
            case.baseline = dict(ok=ok, deltaT=fnum(pl[0][1]) if pl else None,
                                 particles=int(cl.group(1)) + int(cl.group(2)) if cl else None,
                                 wall=sum(s['wall'] for s in steps))
            say(f'  baseline {name}: {steps[-1]["cls"]} in {case.baseline["wall"]:.2f} s'
                + (f', first deltaT {case.baseline["deltaT"]:.3g}' if case.baseline['deltaT'] else '')
                + ('' if ok else f' -- {steps[-1]["prog"]}: {steps[-1]["detail"]}'))
            if not ok:
                baseline_bad.append((name, steps[-1]))
                dest = out / 'failures' / ('baseline-' + name.replace('/', '_'))
                shutil.copytree(folder, dest, dirs_exist_ok=True)
                (dest / 'info.txt').write_text(
                    f'baseline of {name}: the case as shipped (coarse, tiny endTime) fails, so it is not fuzzed\n'
                    f'  {steps[-1]["prog"]}: {steps[-1]["cls"]} {steps[-1]["detail"]}\n'
                    f'  the case and its logs: {dest}\n')
            if not args.keep:
                shutil.rmtree(folder, ignore_errors=True)
        if len(baseline_bad) == len(todo):
            print('fuzz: every case fails unmutated; nothing to fuzz')
            return 1

    def one_trial(k, replay=False):
        label, case, rel, orig, data, descs = make_trial(full_corpus if isinstance(k, str) else corpus,
                                                         args.seed, k) if not args.input else given
        why = ([f'{p} is not built' for p in case.programs(rel) if p not in bins] +
               ['the case fails unmutated' for _ in [0] if case.baseline and not case.baseline['ok']])
        if why:
            return dict(trial=k, label=label, case=case.name, file=rel, mutations=descs, cls='skipped',
                        steps=[dict(prog='-', cls='skipped', detail=why[0], kind='', rc=None, wall=0.0,
                                    peak_kb=0, log='', folder='')], timeout=0, confirmed=False)
        folder = work / trial_name(k)
        shutil.rmtree(folder, ignore_errors=True)
        prepare(case, rel, data, folder)
        timeout = args.timeout
        steps = runner.run_case(case, case.programs(rel), folder, timeout)
        confirmed = False
        # a timeout that looks like a failure gets a longer second try ('slow' needs none)
        if steps[-1]['rc'] is None and steps[-1]['cls'] in FAILURES and args.confirm_factor > 1:
            left = args.time_limit - (time.monotonic() - t_start)
            if replay or left > args.timeout * args.confirm_factor:   # a longer second try
                timeout = args.timeout * args.confirm_factor
                shutil.rmtree(folder, ignore_errors=True)
                prepare(case, rel, data, folder)
                steps = runner.run_case(case, case.programs(rel), folder, timeout)
                confirmed = True
        for s in steps:
            s['folder'] = str(folder)
        cls = steps[-1]['cls']
        res = dict(trial=k, label=label, case=case.name, file=rel, mutations=descs, cls=cls,
                   steps=steps, timeout=timeout, confirmed=confirmed)
        failed = cls in FAILURES or (args.fail_on_vague and cls == 'vague')
        if failed:
            dest = out / 'failures' / f'{trial_name(k)}-{cls}-{case.name.replace("/", "_")}-{Path(rel).name}'
            write_reproducer(dest, k, label, case, rel, orig, data, descs, steps, args, bins, cls, timeout)
            res['reproducer'] = str(dest)
            if cls == 'CRASH' and not args.no_backtrace:
                res['frame'] = backtrace(case, rel, data, steps, bins, args, dest)
                if res['frame']:
                    with open(dest / 'info.txt', 'a') as f:
                        f.write(f'crashed in {res["frame"]}   (backtrace.txt: the run under gdb)\n')
        if not (args.keep or replay):
            shutil.rmtree(folder, ignore_errors=True)
        return res

    if args.input:
        label, _, path = args.input.partition('=')
        hit = [c for c in corpus if c[0] == label]
        if not hit or not path:
            print(f'fuzz: --input LABEL=FILE: LABEL is one of the seeds of --list, not {label!r}', file=sys.stderr)
            return 2
        _, case, rel = hit[0]
        given = (label, case, rel, case.files[rel].read_bytes(), Path(path).read_bytes(), [f'given: {path}'])
        args.replay = 0
    if args.replay is not None:
        res = one_trial(args.replay, replay=True)
        print(f'trial {args.replay}: {res["label"]}')
        for d in res['mutations']:
            print('  ' + d)
        for s in res['steps']:
            print(f'  {s["prog"]}: {s["cls"]} {s["detail"]} (rc {s["rc"]}, {s["wall"]:.2f} s)')
            if s['log']:
                tail = read_log(Path(s['folder']) / s['log'])[-3000:].splitlines()[-12:]
                print('    ' + '\n    '.join(line[:300] for line in tail))
        print(f'case folder: {work / trial_name(args.replay)}')
        if 'reproducer' in res:
            print(f'reproducer: {res["reproducer"]}/reproduce.sh')
        return 1 if res['cls'] in FAILURES else 0

    counts = {c: 0 for c in CLASSES}
    kinds = {}
    results = []
    lock = threading.Lock()
    resf = open(out / 'results.jsonl', 'w')
    n_done = 0
    stopped_by_time = False

    def report(res):
        nonlocal n_done
        with lock:
            n_done += 1
            counts[res['cls']] += 1
            results.append(res)
            resf.write(json.dumps({k: v for k, v in res.items() if k != 'steps'} |
                                  {'steps': [{k: v for k, v in s.items() if k != 'folder'} for s in res['steps']]}) + '\n')
            resf.flush()
            s = res['steps'][-1]
            if 'reproducer' in res:
                kinds.setdefault(signature(res), []).append(res)
                print(f'FAIL {res["cls"]:6s} trial {str(res["trial"]):>5s} {res["label"]} | {"; ".join(res["mutations"])[:160]}'
                      f' | {s["prog"]}: {s["detail"][:140]} | {res["reproducer"]}/reproduce.sh', flush=True)
            else:
                say(f'     {res["cls"]:6s} trial {str(res["trial"]):>5s} {res["label"]} | {"; ".join(res["mutations"])[:110]}'
                    f' | {s["prog"]} {s["wall"]:.2f} s{": " + s["detail"][:90] if s["detail"] else ""}')

    def budget_left():
        return time.monotonic() - t_start < args.time_limit

    def trial_ids():   # the pinned trials first (they do not count in --trials)
        if args.pinned:
            yield from (f'p{i}' for i in range(len(PINNED)))
        n = 0
        while args.trials is None or n < args.trials:
            yield n
            n += 1

    ids = trial_ids()
    try:
        with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
            pending, exhausted = set(), False
            while True:
                while len(pending) < max(1, args.jobs) and not exhausted:
                    if not budget_left():
                        stopped_by_time = exhausted = True
                        break
                    k = next(ids, None)
                    if k is None:
                        exhausted = True
                        break
                    pending.add(pool.submit(one_trial, k))
                if not pending:
                    break
                done, pending = concurrent.futures.wait(pending, return_when=concurrent.futures.FIRST_COMPLETED)
                for f in done:
                    report(f.result())
    except KeyboardInterrupt:
        print('\nfuzz: interrupted; summary of the trials done so far')
    resf.close()

    wall = time.monotonic() - t_start
    n_fail = sum(counts[c] for c in FAILURES) + (counts['vague'] if args.fail_on_vague else 0)
    lines = [f'seed {args.seed}: {n_done} trials in {wall:.0f} s'
             + (f' (stopped by --time-limit {args.time_limit:g} s before --trials {args.trials})'
                if stopped_by_time and args.trials is not None else ''),
             '', f'{"class":8s} {"count":>6s}']
    for c in CLASSES:
        if counts[c] or c in FAILURES:
            lines.append(f'{c:8s} {counts[c]:6d}' + ('   <- failure' if c in FAILURES and counts[c] else ''))
    if baseline_bad:
        lines += ['', 'cases that fail unmutated (not fuzzed):'] + [f'  {n}: {s["prog"]} {s["cls"]} {s["detail"]}'
                                                                   for n, s in baseline_bad]
    if kinds:
        lines += ['', f'{len(kinds)} distinct failure kinds (count, first reproducer):']
        for sig, rs in sorted(kinds.items(), key=lambda kv: (kv[0], -len(kv[1]))):
            r = rs[0]
            lines.append(f'  {len(rs):3d} x {sig}')
            lines.append(f'        e.g. trial {r["trial"]} {r["label"]}: {"; ".join(r["mutations"])[:200]}')
            lines.append(f'        {r["reproducer"]}/reproduce.sh   |   {replay_command(args, r["trial"])}')
    lines += ['', f'reports: {out}']
    text = '\n'.join(lines)
    (out / 'summary.txt').write_text(text + '\n')
    print('\n' + text, flush=True)
    if not args.keep:
        shutil.rmtree(work, ignore_errors=True)
    return 1 if (n_fail or baseline_bad) else 0


if __name__ == '__main__':
    sys.exit(main())
