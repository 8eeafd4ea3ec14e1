/*
alpha_test: whether a fragment is kept under the material's alpha mode (ALPHA_OPAQUE,
ALPHA_MASK, ALPHA_BLEND: pyshade.variant.switch_table.ALPHA_MODE_IDS). Only "mask" drops fragments,
where alpha < cutoff; "opaque" ignores alpha, "blend" weighs by it when blending.
Twin: pyshade.reference.lighting.alpha_test.
*/
#ifndef PYSHADE_ALPHA_TEST
#define PYSHADE_ALPHA_TEST

#define ALPHA_OPAQUE 0
#define ALPHA_MASK 1
#define ALPHA_BLEND 2

bool alpha_test(float alpha, int mode, float cutoff) {
    return mode != ALPHA_MASK || alpha >= cutoff;
}

#endif
