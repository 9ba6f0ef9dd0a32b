#pragma once
// Template body of assemblePrimitives (primitive_assembly.h). Orders follow gallium's decomposition
// for the last-vertex provoking convention that GL uses:
//   triangle strip, odd triangle i: (i+1, i, i+2); even: (i, i+1, i+2)
//   fan: (0, i+1, i+2)
//   quad (a, b, c, d): (a, b, d) and (b, c, d) - the diagonal runs from b to d
//   quad strip i: the quad (2i+2, 2i, 2i+1, 2i+3)
//   polygon: (i+1, i+2, 0), so vertex 0 (GL's provoking vertex for polygons) comes last

namespace swgl::geometry {

namespace assembly_detail {

inline uint8_t flagBit(const uint8_t* edgeFlags, int vertex, int bit) {
    return edgeFlags[vertex] ? static_cast<uint8_t>(1u << bit) : 0;
}

template <class Sink> void emitLines(PrimitiveType type, int count, const PrimitivePiece& piece, Sink& sink) {
    if (type == PrimitiveType::Lines) {
        for (int i = 0; i + 1 < count; i += 2)
            sink.line({{i, i + 1}, i + 1});
        return;
    }
    if (count < 2) return;
    // A later piece of a loop holds the loop's first vertex, then the last one drawn: no line joins them.
    const bool loop = type == PrimitiveType::LineLoop;
    for (int i = loop && !piece.first ? 1 : 0; i + 1 < count; ++i)
        sink.line({{i, i + 1}, i + 1});
    if (loop && piece.last) sink.line({{count - 1, 0}, 0});
}

template <class Sink> void emitTriangleStrip(int count, bool oddFirst, Sink& sink) {
    for (int i = 0; i + 2 < count; ++i) {
        if ((i + oddFirst) & 1)
            sink.triangle({{i + 1, i, i + 2}, kAllEdges, i + 2});
        else
            sink.triangle({{i, i + 1, i + 2}, kAllEdges, i + 2});
    }
}

template <class Sink>
void emitPolygon(int count, const uint8_t* edgeFlags, const PrimitivePiece& piece, Sink& sink) {
    for (int i = 0; i + 2 < count; ++i) {
        // Corners (i+1, i+2, 0): edge i+1 -> i+2 is always a polygon edge; i+2 -> 0 only for the last
        // triangle, 0 -> i+1 only for the first (of the whole polygon: a later piece starts with vertex 0
        // and the last vertex drawn, which no edge joins).
        uint8_t edges = flagBit(edgeFlags, i + 1, 0);
        if (i + 3 == count && piece.last) edges |= flagBit(edgeFlags, i + 2, 1);
        if (i == 0 && piece.first) edges |= flagBit(edgeFlags, 0, 2);
        sink.triangle({{i + 1, i + 2, 0}, edges, 0});
    }
}

template <class Sink> void emitQuad(int a, int b, int c, int d, uint8_t edges, Sink& sink) {
    // `edges`: bit 0 a-b, bit 1 b-c, bit 2 c-d, bit 3 d-a. The diagonal b-d is never a boundary.
    uint8_t first = static_cast<uint8_t>((edges & 1) | ((edges >> 3) & 1) << 2);         // a-b, (b-d), d-a
    uint8_t second = static_cast<uint8_t>(((edges >> 1) & 1) | ((edges >> 2) & 1) << 1); // b-c, c-d, (d-b)
    sink.triangle({{a, b, d}, first, d});
    sink.triangle({{b, c, d}, second, d});
}

} // namespace assembly_detail

template <class Sink>
void assemblePrimitives(PrimitiveType type, int count, const uint8_t* edgeFlags, const PrimitivePiece& piece,
                        Sink& sink) {
    using namespace assembly_detail;
    switch (type) {
    case PrimitiveType::Points:
        for (int i = 0; i < count; ++i)
            sink.point(i);
        return;
    case PrimitiveType::Lines:
    case PrimitiveType::LineLoop:
    case PrimitiveType::LineStrip:
        emitLines(type, count, piece, sink);
        return;
    case PrimitiveType::Triangles:
        for (int i = 0; i + 2 < count; i += 3) {
            uint8_t edges =
                flagBit(edgeFlags, i, 0) | flagBit(edgeFlags, i + 1, 1) | flagBit(edgeFlags, i + 2, 2);
            sink.triangle({{i, i + 1, i + 2}, edges, i + 2});
        }
        return;
    case PrimitiveType::TriangleStrip:
        emitTriangleStrip(count, piece.oddFirstTriangle, sink);
        return;
    case PrimitiveType::TriangleFan:
        for (int i = 0; i + 2 < count; ++i)
            sink.triangle({{0, i + 1, i + 2}, kAllEdges, i + 2});
        return;
    case PrimitiveType::Quads:
        for (int i = 0; i + 3 < count; i += 4) {
            uint8_t edges = flagBit(edgeFlags, i, 0) | flagBit(edgeFlags, i + 1, 1) |
                            flagBit(edgeFlags, i + 2, 2) | flagBit(edgeFlags, i + 3, 3);
            emitQuad(i, i + 1, i + 2, i + 3, edges, sink);
        }
        return;
    case PrimitiveType::QuadStrip:
        // Quad strip edges are all boundaries except the shared rungs (GL 1.5 section 2.6.1 draws
        // the rungs in line mode too, as Mesa does).
        for (int i = 0; i + 3 < count; i += 2)
            emitQuad(i + 2, i, i + 1, i + 3, 0b1111, sink);
        return;
    case PrimitiveType::Polygon:
        emitPolygon(count, edgeFlags, piece, sink);
        return;
    }
}

} // namespace swgl::geometry
