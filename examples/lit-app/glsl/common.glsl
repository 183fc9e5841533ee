// The diffuse factor of a light `to_light` away (not normalized) from a point with unit normal n.
float lambert(vec3 n, vec3 to_light)
{
    return max(dot(n, normalize(to_light)), 0.0);
}
