/* Camera rays with POV-Ray's pixel mapping (POVRAY-PARITY.md, camera). */
#ifndef SCRY_RENDER_CAMERA_H
#define SCRY_RENDER_CAMERA_H

#include "scene/scene.h"
#include "shapes/shape.h"

/* The ray through image position (x, y) of a width x height image, where
 * x runs from 0 (left edge) to width and y from 0 (top edge) to height;
 * the centre of pixel (i, j) is (i + 0.5, j + 0.5). */
ray camera_ray(const camera *c, double x, double y, int width, int height);

/* The same, for every kind of camera (POV-Ray's formulas); false where
 * the camera sees nothing (outside a fisheye's circle): that pixel is
 * black.  camera_ray gives such a ray a zero direction. */
bool camera_ray_at(const camera *c, double x, double y, int width, int height,
                   ray *out);

/* Whether every camera ray starts at the camera's location (so that the
 * interiors it starts in are found once). */
bool camera_rays_share_origin(const camera *c);

bool camera_focal_blur(const camera *c);

/* A ray of a focal-blur camera through image position (x, y), from the
 * point (lens_u, lens_v) of the lens, a disc of radius 0.5: sharp on the
 * plane focal_distance ahead. */
bool camera_ray_blurred(const camera *c, double x, double y, int width,
                        int height, double lens_u, double lens_v, ray *out);

#endif
