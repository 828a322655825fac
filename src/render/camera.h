/* Camera rays with POV-Ray's pixel mapping (POVRAY-PARITY.md, camera). */
#ifndef SCRY_RENDER_CAMERA_H
#define SCRY_RENDER_CAMERA_H

#include "scene/scene.h"
#include "shapes/shape.h"

/* The ray through image position (x, y) of a width x height image, where
 * x runs from 0 (left edge) to width and y from 0 (top edge) to height;
 * the centre of pixel (i, j) is (i + 0.5, j + 0.5). */
ray camera_ray(const camera *c, double x, double y, int width, int height);

#endif
