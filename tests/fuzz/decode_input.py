#!/usr/bin/env python3
"""Prints a swgl_command_fuzz input as a call script (the inverse of encode_seed.py), to read a
finding. Enums print as numbers; lists in [ ]; blobs as x:<hex>."""

import pathlib
import struct
import sys

import encode_seed

SIZES = {"u": 4, "i": 4, "f": 4, "d": 8, "b": 1, "c": 1, "s": 2, "w": 2}


class Reader:
    def __init__(self, data):
        self.data, self.position = data, 0

    def take(self, count):
        chunk = self.data[self.position:self.position + count]
        self.position += count
        return chunk + bytes(count - len(chunk))

    def value(self, letter):
        return struct.unpack(encode_seed.SCALAR_FORMATS[letter], self.take(SIZES[letter]))[0]


def show(value):
    return f"0x{value:x}" if isinstance(value, int) and value > 255 else repr(value)


def decode(data, table, prototypes):
    reader = Reader(data)
    while reader.position < len(data):
        name, signature = table[reader.value("b") % len(table)]
        signature = (signature or encode_seed.prototype_signature(name, prototypes[name])).replace("-", "")
        words = []
        for letter in signature:
            if letter in SIZES:
                words.append(show(reader.value(letter)))
            elif letter in encode_seed.LIST_FORMATS:
                inner = {"F": "f", "D": "d", "I": "i", "U": "u", "S": "s", "C": "b"}[letter]
                items = [show(reader.value(inner)) for _ in range(reader.value("b"))]
                words.append("[ " + " ".join(items) + " ]")
            elif letter == "B":
                words.append("x:" + reader.take(reader.value("w")).hex())
        print(name, *words)


def main():
    table = encode_seed.read_table()
    _, prototypes = encode_seed.read_headers()
    decode(pathlib.Path(sys.argv[1]).read_bytes(), table, prototypes)


if __name__ == "__main__":
    main()
