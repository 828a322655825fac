/* The geometry of light sources, as POV-Ray 3.7 computes it: the ray
 * from a surface point toward a light (or a point of an area light), how
 * much light a spotlight or cylinder light sends that way, and where the
 * points of an area light lie.  No tracing here: trace.c casts the
 * shadow rays. */
#ifndef SCRY_RENDER_LIGHTING_H
#define SCRY_RENDER_LIGHTING_H

#include "math/vec.h"
#include "scene/scene.h"

/* The direction from p toward the light (unit) and how far the light is
 * along it, for the light moved by offset (an area light's point).
 * Parallel and cylinder lights shine along their axis: the distance is
 * then that to the plane through the light across its axis, and may be
 * negative for a point behind that plane. */
void light_ray(const light *l, vec3 p, vec3 offset, vec3 *dir, double *depth);

/* The light's own dimming toward p for the ray light_ray gave: the cone
 * of a spotlight, the beam of a cylinder light, and fading with
 * distance.  0 outside the cone or beam. */
double light_attenuation(const light *l, vec3 p, vec3 dir, double depth);

/* POV-Ray's smooth step: 0 below low, 1 from high on, (3 - 2s)s^2 in
 * between. */
double light_cubic_spline(double low, double high, double pos);

/* The offset from the light's centre of area light point (u, v), u in
 * 0..size1-1 and v in 0..size2-1 (fractional with jitter), on the axes
 * axis1 and axis2 (the light's own, or turned to face the point with
 * orient); circular lights squeeze the square grid into a disc. */
vec3 light_area_offset(const light *l, double u, double v, vec3 axis1,
                       vec3 axis2);

/* orient: axes of the same length as the light's first axis, across the
 * direction dir from the point to the light. */
void light_oriented_axes(const light *l, vec3 dir, vec3 *axis1, vec3 *axis2);

#endif
