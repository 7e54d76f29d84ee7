/* Negative control for tools/check_nofloat.sh: this object must be rejected. */
float upr_negative_control(float a, int b);
float upr_negative_control(float a, int b)
{
    return a * (float)b;
}
