"""The reference scenes' render settings and tolerances, read by render_cycles.py (Cycles) and
compare.py (Lightscope): what each renderer is given besides the glTF file (scenes/<name>.gltf,
written by make_scenes.py), and the known differences between the two renderers that each
tolerance allows for.

Units. Lightscope reads glTF light quantities as photometric (cd, lx, nits) and writes EXR
radiance in W/(m^2 sr) at 683 lm/W. Blender 3.4's importer (Lighting Mode "Standard") turns a point
light of I cd into I/683 W/sr and a sun of E lx into E/683 W/m^2 in Cycles: the same numbers.
Emission and the environment are set by hand (cycles_materials.py, render_cycles.py) to nits/683.

Known differences in every scene. Block errors are relative errors of the mean luminance of
16 x 16 pixel blocks (block_error.py); each tolerance is 1.5 to 3 times the largest median and
90th percentile that seeds 1 to 8 gave on a correct render (README.md has the figures):
  * noise: Lightscope's (photon noise and the blur of its gather radius, at the settings below)
    is the dominant term; Cycles', at the sample counts below, is under 0.1 % of a block (under
    0.5 % in the glass scene's caustic), measured between two seeds;
  * pixel filter: a 1-pixel box in both (Cycles' pixel_filter_type BOX, width 1);
  * environment: Cycles' world is at infinity, Lightscope's photons come from a disc over the
    scene's bounding sphere with the same power: no difference in expectation;
  * path depth: Lightscope stops at 16 interactions, Cycles at 64 bounces; under 0.1 % here;
  * tangents: Lightscope's are the area-weighted dP/du per vertex, Blender's MikkTSpace's; the
    same on these quads and on the UV spheres away from their poles (the normal maps fade out
    towards the poles).
"""

from dataclasses import dataclass

LUMENS_PER_WATT = 683.0
SIZE = 128          # image width and height (pixels)
BLOCK = 16          # block edge (pixels)

@dataclass(frozen=True)
class Reference:
    name: str
    environment: float      # uniform environment radiance (cd/m^2); 0: none
    cycles_samples: int     # Cycles samples per pixel
    iterations: int         # Lightscope iterations (-n)
    photons: int            # Lightscope photons per iteration (-p)
    median: float           # tolerance on the median relative block error
    p90: float              # tolerance on its 90th percentile


REFERENCES = [
    # Glass: Cycles' Glass BSDF (sharp, exact Fresnel) is Lightscope's dielectric layer plus
    # refraction at roughness 0. The light is an emissive sphere of 5 cm radius in both, not a
    # punctual light, so that Cycles' path tracing finds the refracted caustic too (through the
    # light's BSDF-sampled hits; its blocks are Cycles' noisiest); Cycles' Emission is two-sided,
    # the glTF's one-sided, which changes nothing on a closed sphere. The bulb's reflection in the
    # ball is a sub-pixel highlight that only some of Lightscope's jittered camera rays meet.
    Reference("glass_sphere", environment=0.0, cycles_samples=32768, iterations=64,
              photons=400000, median=0.02, p90=0.06),
    # Normal map: Diffuse BSDF with Blender's Normal Map node (tangent space). Both renderers
    # shadow a normal-mapped diffuse surface by Chiang et al.'s bump term (Cycles'
    # bump_shadowing_term, Lightscope's shading/bump_shadowing.h: without it p90 was 0.136 here)
    # and bend a mapped normal whose mirror image of the view would fall below the surface (the
    # Normal Map node's ensure_valid_reflection, Lightscope's reflectionSafeNormal: without it the
    # ball's rim was black where the map leans away). Lightscope bends a photon's normal by the
    # photon's arriving direction, Cycles by the camera side's: this only matters for light the
    # ball reflects onto the dark floor. Where the mapped normal leans over, Cycles takes no light
    # from below the geometric surface and Lightscope keeps the interpolated normal if the mapped
    # one points below it. Tolerances as measured on the scene without its normal map.
    Reference("normal_map", environment=1000.0, cycles_samples=4096, iterations=64,
              photons=400000, median=0.03, p90=0.07),
    # The same kind of normal map (30 degrees) on rough metal (Principled v1, metallic 1,
    # roughness 0.5): the map turns the glossy reflection between sky and floor; the bend of the
    # mapped normal as above, no bump term (Cycles applies it to diffuse closures only).
    # Tolerances as measured without the normal map: glossy gathers are noisier.
    Reference("normal_map_glossy", environment=1000.0, cycles_samples=4096, iterations=64,
              photons=400000, median=0.04, p90=0.08),
    # Alpha mask: Cycles cuts the base colour texture's alpha at the cut-off (Math less-than, to
    # a Transparent BSDF) as Lightscope's intersection filter does; both sample it bilinearly and
    # decode the sRGB colour. The sun has no angular size in either (the importer's 0.53 degrees
    # set to 0).
    Reference("alpha_leaves", environment=3000.0, cycles_samples=4096, iterations=64,
              photons=400000, median=0.02, p90=0.04),
    # Brushed metal: Principled v1 (metallic 1) with the anisotropy mapped onto its alphas
    # (cycles_materials.py) and its tangent from the UV map. Its metal Fresnel is the dielectric
    # curve rescaled to F0 = base colour, not Schlick's: under 0.5 % at base colour 0.9. The point
    # light has no size in either (the importer's 0.25 m radius set to 0).
    Reference("brushed_metal", environment=3.0, cycles_samples=4096, iterations=64,
              photons=400000, median=0.02, p90=0.06),
]
