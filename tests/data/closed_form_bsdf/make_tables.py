#!/usr/bin/python3
"""Writes one closed-form BRDF as the three table formats Lampyris reads, for tests that compare
the traced tables with the formula (tests/trace/test_closed_form_bsdf_tables.cpp) and fits that
must give its parameters back (tests/bsdf/test_fit.cpp).

Independent of the project's code: only NumPy and the formats' own definitions.

The BRDF, in 1/sr and without the cosine (wo toward the source, wi toward the observer, both
pointing away from the surface, z the normal):

    f(wo, wi) = RHO / pi + A / (B + |beta - beta0|^G)

beta = (wi.x, wi.y), the scattered direction projected on the surface, beta0 = (-wo.x, -wo.y),
the mirror direction projected (Harvey's ABg).

Files (run `/usr/bin/python3 make_tables.py` in this folder to write them again):
- lambert_abg.bsdf   Zemax tabular BSDF, PlaneSymmetrical, grid about the specular ray
                     (ScatterRadial from it, ScatterAzimuth about it, 0 pointing toward the
                     normal), TIS per block = the exact integral of f cos over the hemisphere.
- lambert_abg.csv    The scene file's CSV (theta_i_deg,phi_i_deg,theta_s_deg,phi_s_deg,value),
                     every row at phi_i = 30 deg, so phi_s is relative to it.
- lambert_abg_klems.xml  LBNL/WINDOW BSDF XML, Klems Full basis, front reflection only:
                     M[out, in] = the mean of f cos over the outgoing patch per projected solid
                     angle, for the incidence at the incident patch's centre. An incident patch
                     (theta, phi) is the direction the incoming light travels (theta from the
                     inward normal), so a mirror's matrix is diagonal.

For the fits (coarser CSV grids, incidences 0, 30, 60 deg): abg.csv (the ABg term alone, A 0.02,
B 0.004, g 1.7), ggx.csv (GGX reflection of a dielectric coat: Walter et al. 2007,
f = D G2 F / (4 cos_o cos_i), Trowbridge-Reitz D, height-correlated Smith G2 (Heitz 2014), the
unpolarised Fresnel reflectance at cos(wo, h); alpha 0.25, ior 1.5) and lambert_ggx.csv (0.5/pi
plus GGX alpha 0.15, ior 1.6).
"""
import numpy as np

RHO, A, B, G = 0.3, 0.05, 0.15, 2.0
ZEMAX_INCIDENCES = [0.0, 20.0, 40.0, 60.0]
CSV_INCIDENCES = [20.0, 40.0]
CSV_PHI_I = 30.0
DEG = np.pi / 180

# The Klems Full basis: ring bounds (deg), the ring's nominal theta, patches per ring.
KLEMS_BOUNDS = [0, 5, 15, 25, 35, 45, 55, 65, 75, 90]
KLEMS_THETA = [0, 10, 20, 30, 40, 50, 60, 70, 82.5]
KLEMS_PHIS = [1, 8, 16, 20, 24, 24, 24, 16, 12]


def brdf(wo, wi):
    """f(wo, wi) for arrays of unit vectors (..., 3)."""
    d = np.hypot(wi[..., 0] + wo[..., 0], wi[..., 1] + wo[..., 1])
    return RHO / np.pi + A / (B + d**G)


def abg_only(wo, wi, a=0.02, b=0.004, g=1.7):
    d = np.hypot(wi[..., 0] + wo[..., 0], wi[..., 1] + wo[..., 1])
    return a / (b + d**g)


def fresnel_dielectric(c, eta):
    """Unpolarised reflectance from the outside (air) at cosine c, eta = n_inside."""
    sin2t = (1 - c * c) / (eta * eta)
    ct = np.sqrt(np.maximum(0.0, 1 - sin2t))
    rs = (c - eta * ct) / (c + eta * ct)
    rp = (eta * c - ct) / (eta * c + ct)
    return np.where(sin2t >= 1, 1.0, 0.5 * (rs * rs + rp * rp))


def ggx_dielectric(wo, wi, alpha, ior):
    h = wo + wi
    h = h / np.linalg.norm(h, axis=-1, keepdims=True)
    a2 = alpha * alpha
    d = a2 / (np.pi * (h[..., 2] ** 2 * (a2 - 1) + 1) ** 2)

    def lam(c):
        return 0.5 * (np.sqrt(1 + a2 * (1 - c * c) / (c * c)) - 1)

    co, ci = wo[..., 2], wi[..., 2]
    g2 = 1 / (1 + lam(co) + lam(ci))
    f = fresnel_dielectric(np.sum(wo * h, axis=-1), ior)
    return d * g2 * f / (4 * co * ci)


def incidence(theta_deg, phi_deg=0.0):
    t, p = theta_deg * DEG, phi_deg * DEG
    return np.array([np.sin(t) * np.cos(p), np.sin(t) * np.sin(p), np.cos(t)])


def hemisphere_albedo(wo, n=1500):
    """Integral of f cos over the upper hemisphere: f averaged over the unit disk of beta
    (projected solid angle is area in beta), midpoint rule in (r^2, phi), times pi."""
    s = (np.arange(n) + 0.5) / n  # r^2, uniform in projected solid angle
    phi = (np.arange(2 * n) + 0.5) / (2 * n) * 2 * np.pi
    r = np.sqrt(s)[:, None]
    wi = np.stack(np.broadcast_arrays(r * np.cos(phi), r * np.sin(phi), np.sqrt(1 - r**2)), axis=-1)
    return np.pi * brdf(wo, wi).mean()


def fmt(v):
    return "%.6g" % v


def write_zemax(path):
    azimuths = np.arange(0, 181, 5.0)
    radials = np.concatenate([np.arange(0, 30, 1.0), np.arange(30, 181, 2.0)])
    lines = ["# Closed-form BRDF written by make_tables.py (not measured):",
             "# f = %g/pi + %g / (%g + |beta - beta0|^%g)" % (RHO, A, B, G),
             "Source  Measured", "Symmetry  PlaneSymmetrical", "SpectralContent  Monochrome",
             "ScatterType  BRDF", "SampleRotation  1", "0",
             "AngleOfIncidence  %d" % len(ZEMAX_INCIDENCES), "\t".join(fmt(a) for a in ZEMAX_INCIDENCES),
             "ScatterAzimuth %d" % len(azimuths), "\t".join(fmt(a) for a in azimuths),
             "ScatterRadial %d" % len(radials), "\t".join(fmt(r) for r in radials),
             "", "Monochrome", "DataBegin"]
    for ti in ZEMAX_INCIDENCES:
        wo = incidence(ti)
        # The specular ray, and the unit vector at right angles to it in the plane of incidence
        # pointing toward the normal (ScatterAzimuth 0); +y completes the frame (90 deg).
        spec = np.array([-wo[0], -wo[1], wo[2]])
        toward_normal = np.array([0.0, 0.0, 1.0]) - spec[2] * spec
        if np.linalg.norm(toward_normal) < 1e-12:
            toward_normal = np.array([1.0, 0.0, 0.0])
        toward_normal /= np.linalg.norm(toward_normal)
        side = np.array([0.0, 1.0, 0.0])
        lines.append("TIS " + fmt(hemisphere_albedo(wo)))
        r = radials[None, :, None] * DEG
        a = azimuths[:, None, None] * DEG
        wi = spec * np.cos(r) + (toward_normal * np.cos(a) + side * np.sin(a)) * np.sin(r)
        # Below the horizon the formula is continued, so interpolation near it stays smooth.
        values = brdf(wo, wi)
        for row in values:  # one line per azimuth, one value per radial angle
            lines.append("\t".join(fmt(v) for v in row))
    lines.append("DataEnd")
    with open(path, "w") as out:
        out.write("\n".join(lines) + "\n")


def write_csv(path):
    thetas = np.arange(0, 89, 2.0)
    phis = np.arange(0, 181, 4.0)  # relative to phi_i; the reader mirrors (180, 360)
    rows = ["theta_i_deg,phi_i_deg,theta_s_deg,phi_s_deg,value"]
    for ti in CSV_INCIDENCES:
        wo = incidence(ti, CSV_PHI_I)
        for ts in thetas:
            for ps in phis:
                phi_s = CSV_PHI_I + ps
                wi = incidence(ts, phi_s)
                rows.append("%s,%s,%s,%s,%s" % (fmt(ti), fmt(CSV_PHI_I), fmt(ts), fmt(phi_s), fmt(brdf(wo, wi))))
    with open(path, "w") as out:
        out.write("\n".join(rows) + "\n")


def write_fit_csv(path, f):
    """A small plane-symmetric CSV of f (phi_i = 0) for the fits."""
    rows = ["theta_i_deg,phi_i_deg,theta_s_deg,phi_s_deg,value"]
    for ti in [0.0, 30.0, 60.0]:
        wo = incidence(ti)
        for ts in np.arange(0, 89, 4.0):
            for ps in np.arange(0, 181, 15.0):
                rows.append("%s,0,%s,%s,%s" % (fmt(ti), fmt(ts), fmt(ps), fmt(f(wo, incidence(ts, ps)))))
    with open(path, "w") as out:
        out.write("\n".join(rows) + "\n")


def klems_patches():
    """(theta_lo, theta_hi, phi_lo, phi_hi, theta_centre, phi_centre) per patch, degrees; patch
    j of a ring is centred on phi = j * 360 / n."""
    out = []
    for k, n in enumerate(KLEMS_PHIS):
        dphi = 360.0 / n
        for j in range(n):
            out.append((KLEMS_BOUNDS[k], KLEMS_BOUNDS[k + 1], (j - 0.5) * dphi, (j + 0.5) * dphi, KLEMS_THETA[k], j * dphi))
    return out


def klems_matrix(n=24):
    patches = klems_patches()
    m = np.zeros((len(patches), len(patches)))
    u = (np.arange(n) + 0.5) / n
    for i, (_, _, _, _, tc, pc) in enumerate(patches):
        # The incoming light travels along (tc, pc) toward the surface: wo points back at it.
        travel = incidence(tc, pc)
        wo = np.array([-travel[0], -travel[1], travel[2]])
        for o, (tlo, thi, plo, phi_hi, _, _) in enumerate(patches):
            s0, s1 = np.sin(tlo * DEG) ** 2, np.sin(thi * DEG) ** 2
            r = np.sqrt(s0 + (s1 - s0) * u)[:, None]  # uniform in sin^2: projected solid angle
            ph = ((plo + (phi_hi - plo) * u) * DEG)[None, :]
            wi = np.stack(np.broadcast_arrays(r * np.cos(ph), r * np.sin(ph), np.sqrt(1 - r**2)), axis=-1)
            m[o, i] = brdf(wo, wi).mean()
    return m


def write_klems(path):
    m = klems_matrix()
    blocks = []
    for k, n in enumerate(KLEMS_PHIS):
        blocks.append("\t\t\t\t\t<AngleBasisBlock>\n\t\t\t\t\t\t<Theta>%s</Theta>\n\t\t\t\t\t\t<ThetaBounds>\n"
                      "\t\t\t\t\t\t\t<LowerTheta>%s</LowerTheta>\n\t\t\t\t\t\t\t<UpperTheta>%s</UpperTheta>\n"
                      "\t\t\t\t\t\t</ThetaBounds>\n\t\t\t\t\t\t<nPhis>%d</nPhis>\n\t\t\t\t\t</AngleBasisBlock>"
                      % (fmt(KLEMS_THETA[k]), fmt(KLEMS_BOUNDS[k]), fmt(KLEMS_BOUNDS[k + 1]), n))
    # IncidentDataStructure Columns: each text row one outgoing patch, each column one incident.
    data = "\n".join(" ".join("%.5g" % v for v in row) for row in m)
    text = """<?xml version="1.0" encoding="UTF-8"?>
<WindowElement xmlns="http://windows.lbl.gov">
\t<WindowElementType>System</WindowElementType>
\t<Optical>
\t\t<Layer>
\t\t\t<Material>
\t\t\t\t<Name>closed-form Lambert %g + ABg A %g B %g g %g (make_tables.py)</Name>
\t\t\t\t<DeviceType>Other</DeviceType>
\t\t\t</Material>
\t\t\t<DataDefinition>
\t\t\t\t<IncidentDataStructure>Columns</IncidentDataStructure>
\t\t\t\t<AngleBasis>
\t\t\t\t\t<AngleBasisName>LBNL/Klems Full</AngleBasisName>
%s
\t\t\t\t</AngleBasis>
\t\t\t</DataDefinition>
\t\t\t<WavelengthData>
\t\t\t\t<LayerNumber>System</LayerNumber>
\t\t\t\t<Wavelength unit="Integral">Visible</Wavelength>
\t\t\t\t<WavelengthDataBlock>
\t\t\t\t\t<WavelengthDataDirection>Reflection Front</WavelengthDataDirection>
\t\t\t\t\t<ColumnAngleBasis>LBNL/Klems Full</ColumnAngleBasis>
\t\t\t\t\t<RowAngleBasis>LBNL/Klems Full</RowAngleBasis>
\t\t\t\t\t<ScatteringDataType>BRDF</ScatteringDataType>
\t\t\t\t\t<ScatteringData>
%s
\t\t\t\t\t</ScatteringData>
\t\t\t\t</WavelengthDataBlock>
\t\t\t</WavelengthData>
\t\t</Layer>
\t</Optical>
</WindowElement>
""" % (RHO, A, B, G, "\n".join(blocks), data)
    with open(path, "w") as out:
        out.write(text)


if __name__ == "__main__":
    write_zemax("lambert_abg.bsdf")
    write_csv("lambert_abg.csv")
    write_klems("lambert_abg_klems.xml")
    write_fit_csv("abg.csv", abg_only)
    write_fit_csv("ggx.csv", lambda wo, wi: ggx_dielectric(wo, wi, 0.25, 1.5))
    write_fit_csv("lambert_ggx.csv", lambda wo, wi: 0.5 / np.pi + ggx_dielectric(wo, wi, 0.15, 1.6))
    for ti in ZEMAX_INCIDENCES:
        print("incidence %g deg: integral of f cos = %.6f" % (ti, hemisphere_albedo(incidence(ti))))
