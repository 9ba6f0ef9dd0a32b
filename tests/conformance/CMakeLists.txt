# conformance scenes against Mesa OSMesa
