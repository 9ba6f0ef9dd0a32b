#!/usr/bin/env python3
"""Turns readable call scripts (seeds/*.calls) into swgl_command_fuzz inputs (corpus/*).

A script holds one call a line: its name as the decoder table spells it, then its arguments.
    glEnable GL_LIGHTING
    glLightfv GL_LIGHT0 GL_POSITION 0 0 1 0
    glTexImage2D GL_TEXTURE_2D 0 GL_RGBA 2 2 0 GL_RGBA GL_UNSIGNED_BYTE 1 x:ff0000ff00ff00ff0000ffffffffffff
'#' starts a comment. Enums are GL names (or numbers); floats take nan, inf and -inf. A list argument
(F, D, I, U, S, C in a row's signature) takes the rest of the line, or the words between [ and ];
a blob (B) is x:<hex>, <count>*<byte in hex> (e.g. 64*ff), or nothing.

The opcode of a call is its row in the decoder table, read from the decoder sources in the order
command_fuzz.cpp joins them; a row with an empty signature takes the scalars of its C prototype,
read from include/GL. So the encoder and the fuzzer cannot disagree on the layout.
"""

import argparse
import os
import pathlib
import re
import struct
import subprocess
import sys

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent.parent
DECODER_FILES = ["decoders_state.cpp", "decoders_arrays.cpp", "decoders_images.cpp", "decoders_queries.cpp"]
HEADERS = ["include/GL/gl.h", "include/GL/glext.h", "include/GL/osmesa.h"]

# One letter a value: how scalar C types of the GL headers are read by the fuzzer (fuzz_input.h).
C_TYPE_LETTERS = {
    "GLenum": "u", "GLuint": "u", "GLbitfield": "u", "GLint": "i", "GLsizei": "i",
    "GLfloat": "f", "GLclampf": "f", "GLdouble": "d", "GLclampd": "d", "GLboolean": "b",
    "GLubyte": "b", "GLbyte": "c", "GLshort": "s", "GLushort": "w",
}
SCALAR_FORMATS = {"u": "<I", "i": "<i", "f": "<f", "d": "<d", "b": "<B", "c": "<b", "s": "<h", "w": "<H"}
LIST_FORMATS = {"F": "<f", "D": "<d", "I": "<i", "U": "<I", "S": "<h", "C": "<B"}


def read_table():
    rows = []
    for name in DECODER_FILES:
        text = (HERE / name).read_text()
        rows += re.findall(r'^\s*\{"(\w+)", "([\w-]*)",\s', text, re.M)
    return rows


def read_headers():
    enums, prototypes = {}, {}
    for header in HEADERS:
        text = (ROOT / header).read_text()
        for name, value in re.findall(r"^#define (GL_\w+|OSMESA_\w+)\s+(0x[0-9A-Fa-f]+|\d+)\b", text, re.M):
            enums.setdefault(name, int(value, 0))
        for name, params in re.findall(r"^GLAPI [^(]*?\b(\w+)\s*\(([^)]*)\);", text, re.M):
            prototypes.setdefault(name, params)
    return enums, prototypes


def prototype_signature(name, params):
    letters = ""
    for param in params.split(","):
        param = param.strip()
        if param in ("void", ""):
            continue
        c_type = param.replace("const ", "").split()[0]
        if "*" in param or c_type not in C_TYPE_LETTERS:
            sys.exit(f"{name}: parameter '{param}' is not a scalar; give the row a signature")
        letters += C_TYPE_LETTERS[c_type]
    return letters


def number(word, enums, letter):
    if word in enums:
        return enums[word]
    if letter in "fdFD":
        return float(word)
    return int(word, 0)


def encode_blob(word):
    if word is None:
        data = b""
    elif word.startswith("x:"):
        data = bytes.fromhex(word[2:])
    elif "*" in word:
        count, byte = word.split("*")
        data = bytes([int(byte, 16)]) * int(count)
    else:
        sys.exit(f"blob '{word}': write x:<hex> or <count>*<byte>")
    return struct.pack("<H", len(data)) + data


def take_list(words):
    if words and words[0] == "[":
        end = words.index("]")
        return words[1:end], words[end + 1:]
    return words, []


def encode_call(line, table, enums, prototypes):
    words = line.split()
    name, words = words[0], words[1:]
    matches = [i for i, row in enumerate(table) if row[0] == name]
    if not matches:
        sys.exit(f"unknown call '{name}'")
    opcode = matches[0]
    signature = table[opcode][1] or prototype_signature(name, prototypes[name])
    signature = signature.replace("-", "")
    out = struct.pack("<B", opcode)
    for letter in signature:
        if letter in SCALAR_FORMATS:
            out += struct.pack(SCALAR_FORMATS[letter], number(words.pop(0), enums, letter) if words else 0)
        elif letter in LIST_FORMATS:
            items, words = take_list(words)
            out += struct.pack("<B", len(items))
            out += b"".join(struct.pack(LIST_FORMATS[letter], number(w, enums, letter)) for w in items)
        elif letter == "B":
            out += encode_blob(words.pop(0) if words else None)
    if words:
        sys.exit(f"{name}: arguments left over: {words}")
    return out


def encode_script(path, table, enums, prototypes):
    data = b""
    for line in path.read_text().splitlines():
        line = line.split("#")[0].strip()
        if line:
            data += encode_call(line, table, enums, prototypes)
    return data


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scripts", nargs="*", type=pathlib.Path, help="default: seeds/*.calls")
    parser.add_argument("--out", type=pathlib.Path, default=HERE / "corpus")
    parser.add_argument("--check", action="store_true", help="fail if a corpus file differs from its script")
    parser.add_argument("--fuzzer", type=pathlib.Path, help="with --check: also compare the built table")
    args = parser.parse_args()
    table = read_table()
    if args.fuzzer:
        listing = subprocess.run([args.fuzzer], env=dict(os.environ, SWGL_FUZZ_LIST_CALLS="1"),
                                 capture_output=True, text=True, check=True).stdout.split()
        if listing != [name for name, _ in table]:
            sys.exit("the decoder table read from the sources differs from the fuzzer's")
    enums, prototypes = read_headers()
    stale = []
    for script in args.scripts or sorted((HERE / "seeds").glob("*.calls")):
        target = args.out / script.stem
        data = encode_script(script, table, enums, prototypes)
        if args.check:
            if not target.exists() or target.read_bytes() != data:
                stale.append(str(target))
        else:
            target.write_bytes(data)
    if stale:
        sys.exit("corpus files out of date (run tests/fuzz/encode_seed.py): " + " ".join(stale))


if __name__ == "__main__":
    main()
