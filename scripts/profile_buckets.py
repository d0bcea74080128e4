#!/usr/bin/env python3
"""Where a render's time goes, from a perf profile: reads `perf report --no-children --sort
dso,sym --stdio -q` (self time per symbol) on stdin and sums it into the buckets of
docs/benchmarks.md ("Where the time goes"), by shared object and symbol name; the first bucket
whose pattern matches wins. Prints one Markdown table row per bucket and the symbols that fell
into "other" (so the patterns can be kept honest).

    perf report -i perf.data --no-children --sort dso,sym --stdio -q | scripts/profile_buckets.py NAME [--header]
"""
import re
import sys

# (bucket, dso regex, symbol regex). Order matters: the first match wins.
BUCKETS = [
    ("ray queries (Embree)", r"libembree", r""),
    ("ray queries (Embree)", r"", r"EmbreeScene::(intersect|unoccluded)|rtc(Intersect|Occluded)"),
    ("scene load", r"", r"Parser|Tokenizer|parse|[Pp]ly|SceneBuilder|buildScene|readImage|stbi|"
                         r"Imf_|exr|Image::resampled|MIPMap::build|loadImage"),
    ("hit records", r"", r"[Ii]nteraction|Triangle::|Sphere::|Disk::|Cylinder::|BilinearPatch|"
                          r"Curve|AlphaMasked|shadingFrame|Frame::"),
    ("materials (BSDFs, textures)", r"", r"BxDF|BSDF|Material|Texture|Texel|MIPMap|TrowbridgeReitz|"
                                          r"[Ff]resnel|bump|normalMap|Microfacet|Conductor|"
                                          r"Dielectric|Layered|Spectrum"),
    ("light sampling", r"", r"Light|PiecewiseConstant|AliasTable|sampleDirectLight|toSphere|"
                             r"equalArea|EqualArea|sampleUniformCone|sampleSphericalTriangle"),
    ("sampler draws", r"", r"Sampler|Sobol|sobol|[Oo]wen|[Ss]cramble|radicalInverse|Halton|"
                            r"hash|Hash|mixBits|morton|Morton|BlueNoise"),
    ("film and filter", r"", r"Film|Filter|addSample|[Ss]plat|ExactSum"),
    ("integrator logic", r"", r"Integrator|::Li\b|randomWalk|RandomWalk|connect|Connection|"
                               r"misWeight|Mis|Vertex|Subpath|Camera"),
    ("math library (sincos, exp, complex)", r"libm\.|libgcc", r""),
    ("threads, kernel, allocation", r"kernel|libtbb|libc\.so|ld-linux", r""),
]


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    name = args[0] if args else "profile"
    totals, other = {}, []
    line_re = re.compile(r"^\s*([0-9.]+)%\s+(\S+)\s+\[[.k]\]\s+(.*)$")
    for line in sys.stdin:
        m = line_re.match(line)
        if not m:
            continue
        pct, dso, sym = float(m.group(1)), m.group(2), m.group(3).strip()
        for bucket, dso_re, sym_re in BUCKETS:
            if (dso_re and re.search(dso_re, dso)) or (sym_re and re.search(sym_re, sym)):
                totals[bucket] = totals.get(bucket, 0.0) + pct
                break
        else:
            totals["other"] = totals.get("other", 0.0) + pct
            other.append((pct, dso, sym))
    order = []
    for b in [b for b, _, _ in BUCKETS] + ["other"]:
        if b not in order:
            order.append(b)
    if "--header" in sys.argv:
        print("| scene | " + " | ".join(order) + " |")
        print("|---" * (len(order) + 1) + "|")
    print("| %s | %s |" % (name, " | ".join("%.1f%%" % totals.get(b, 0.0) for b in order)))
    other.sort(reverse=True)
    if other:
        print("  other, largest: " + "; ".join("%.2f%% %s" % (p, s[:60]) for p, _, s in other[:6]),
              file=sys.stderr)


if __name__ == "__main__":
    main()
