"""The C twin of :mod:`scenarios.preprocessing`: one static function per formula, same name.

Each C function does the Python function's arithmetic in the same order (Python's
float ``%`` included), so in double the generated controller reads the rule files'
inputs to the bit. When a formula changes in preprocessing.py, change it here;
``tests/test_codegen_controller.py`` checks that every public function there has its
twin here.
"""

from __future__ import annotations

# {p}: the controller prefix with "_"; {R}: its real type; {L:x}: a literal; {m:f}: a <math.h> function.
FUNCTIONS: dict[str, str] = {
    "wrap_deg": """\
/* wrap(theta) = ((theta + 180) mod 360) - 180, into [-180, 180) */
static {R} {p}wrap_deg({R} angle_deg) { return {p}pymod(angle_deg + {L:180}, {L:360}) - {L:180}; }""",
    "robot_frame_bearing_deg": """\
/* A world direction seen from the robot: wrap(phi - phi_robot), in degrees */
static {R} {p}robot_frame_bearing_deg({R} world_direction_rad, {R} heading_rad)
{
    return {p}wrap_deg({p}degrees(world_direction_rad - heading_rad));
}""",
    "velocity_direction_deg": """\
/* theta_obs_v: direction of a world velocity in the robot frame (atan2(0, 0) = 0: "forward") */
static {R} {p}velocity_direction_deg({R} vx, {R} vy, {R} heading_rad)
{
    return {p}robot_frame_bearing_deg({m:atan2}(vy, vx), heading_rad);
}""",
    "delta_theta_deg": """\
/* Delta theta_fault-boundary = |wrap(theta_fault - theta_boundary)|, in [0, 180] */
static {R} {p}delta_theta_deg({R} theta_fault_deg, {R} theta_boundary_deg)
{
    {R} d = {p}wrap_deg(theta_fault_deg - theta_boundary_deg);
    return d < {L:0} ? -d : (d == {L:0} ? {L:0} : d);  /* Python's abs: abs(-0.0) = 0.0 */
}""",
    "stopping_distance_m": """\
/* d_stop = v_max^2 / (2 a_max) */
static {R} {p}stopping_distance_m({R} v_max, {R} a_max) { return v_max * v_max / ({L:2} * a_max); }""",
    "delay_distance_m": """\
/* d_delay = v_max * t_delay */
static {R} {p}delay_distance_m({R} v_max, {R} t_delay) { return v_max * t_delay; }""",
    "static_safety_radius_m": """\
/* R_safe_sta = d_stop + d_delay + eps_sensor */
static {R} {p}static_safety_radius_m({R} v_max, {R} a_max, {R} t_delay, {R} sensor_error)
{
    return {p}stopping_distance_m(v_max, a_max) + {p}delay_distance_m(v_max, t_delay) + sensor_error;
}""",
    "relative_speed_mps": """\
/* v_rel = |v_obs - v_robot| (vectors, world frame), as geometry.norm: sqrt(dx^2 + dy^2) */
static {R} {p}relative_speed_mps({R} obs_vx, {R} obs_vy, {R} robot_vx, {R} robot_vy)
{
    return {p}norm(obs_vx - robot_vx, obs_vy - robot_vy);
}""",
    "dynamic_safety_radius_m": """\
/* R_safe_dyn = R_safe_sta + k * v_rel^2 / (2 a_max) */
static {R} {p}dynamic_safety_radius_m({R} r_safe_static, {R} k_s, {R} v_rel, {R} a_max)
{
    return r_safe_static + k_s * v_rel * v_rel / ({L:2} * a_max);
}""",
    "breached_level": """\
/* L = d_obs / R_safe (>= 0; < 1 means inside the safety boundary) */
static {R} {p}breached_level({R} distance_m, {R} safety_radius_m)
{
    return (distance_m > {L:0} ? distance_m : {L:0}) / safety_radius_m;
}""",
    "block_angle_deg": """\
/* theta_block = wrap(theta_fault - theta_obs): 0 when the obstacle sits on the way to the fault */
static {R} {p}block_angle_deg({R} theta_fault_deg, {R} theta_obs_deg) { return {p}wrap_deg(theta_fault_deg - theta_obs_deg); }""",
    "dynamic_trend_deg": """\
/* theta_dyn_trend = wrap(theta_rel_v - theta_obs); +-180 = moving straight at the robot (Approach) */
static {R} {p}dynamic_trend_deg({R} theta_rel_v_deg, {R} theta_obs_deg) { return {p}wrap_deg(theta_rel_v_deg - theta_obs_deg); }""",
    "static_trend_deg": """\
/* theta_sta_trend = wrap(180 - theta_obs): a still obstacle drifts backwards past the robot */
static {R} {p}static_trend_deg({R} theta_obs_deg) { return {p}wrap_deg({L:180} - theta_obs_deg); }""",
    "equipment_bearing_deg": """\
/* theta_boundary: bearing of the nearest equipment, blended across a corner (deg). Each wall's
 * unit vector weighted by exp(-(d - d_min) / blend_m), theta_boundary the direction of the sum;
 * blend_m = 0: the bearing of the nearest wall (the first of equals), the paper's definition. */
static {R} {p}equipment_bearing_deg(const {p}wall *walls, int n, {R} blend_m)
{
    {R} nearest = walls[0].distance, sx = {L:0}, sy = {L:0}, w;
    int k;
    for (k = 1; k < n; k++) nearest = {p}pymin(nearest, walls[k].distance);
    if (blend_m <= {L:0}) {
        for (k = 0; walls[k].distance != nearest; k++) continue;
        return {p}degrees(walls[k].bearing);
    }
    for (k = 0; k < n; k++) {
        w = {m:exp}(-(walls[k].distance - nearest) / blend_m);
        sx += w * {m:cos}({p}radians({p}degrees(walls[k].bearing)));
        sy += w * {m:sin}({p}radians({p}degrees(walls[k].bearing)));
    }
    return {p}degrees({m:atan2}(sy, sx));
}""",
    "collision_course_deg": """\
/* theta_block of a MOVING obstacle = wrap(theta_trend + 180): 0 when its relative motion points
 * straight at the robot, +-90 across the line of sight, +-180 straight away */
static {R} {p}collision_course_deg({R} trend_deg) { return {p}wrap_deg(trend_deg + {L:180}); }""",
    "predicted_clearance_m": """\
/* One sample of predicted_clearance_m: the gap at time t, math.hypot's (exact = 1) or, for the
 * search below, with sqrt(dx^2 + dy^2) in its place (exact = 0); *slack bounds how far that can
 * be from the exact gap (the naive root is within 2.5 units in the last place of the true one,
 * math.hypot within 1; 2^-40 of the magnitudes is some 250 times that). */
static {R} {p}gap_at({R} x0, {R} y0, {R} vx, {R} vy, {R} hl, {R} hw, {R} radius_m, {R} t, int exact, {R} *slack)
{
    {R} dx = {m:fabs}(x0 + vx * t) - hl, dy = {m:fabs}(y0 + vy * t) - hw;
    {R} px = {p}pymax(dx, {L:0}), py = {p}pymax(dy, {L:0}), inside = {p}pymin({p}pymax(dx, dy), {L:0});
    {R} h = exact ? {p}pyhypot(px, py) : {m:sqrt}(px * px + py * py);
    *slack = {L:9.094947017729282e-13} * (h + {m:fabs}(inside) + {m:fabs}(radius_m)) + {L:1e-30};
    return h + inside - radius_m;
}

/* Least gap between the footprint (length x width, centred on the robot's centre) and an obstacle
 * moving at velocity_rel relative to the robot (heading held) over the next horizon_s, sampled
 * at `samples` (at most {P}_CLEARANCE_SAMPLES) instants. (rx, ry) = robot centre minus obstacle
 * centre, world. Python's loop takes math.hypot at every sample; its minimum is the same when
 * math.hypot is taken only where it can be the minimum: a first pass bounds the minimum from
 * above with the cheap root, the second takes the exact gap of each sample that can lie below
 * that bound (a few at most; in float every sample: float is not promised to the bit). */
static {R} {p}predicted_clearance_m({R} rx, {R} ry, {R} vrx, {R} vry, {R} heading_rad, {R} radius_m,
                                   {R} length, {R} width, {R} horizon_s, int samples)
{
    {R} c = {m:cos}(heading_rad), s_ = {m:sin}(heading_rad), qx = -rx, qy = -ry;
    {R} x0 = qx * c + qy * s_, y0 = -qx * s_ + qy * c;  /* obstacle in the robot frame */
    {R} vx = vrx * c + vry * s_, vy = -vrx * s_ + vry * c;
    {R} hl = length / {L:2}, hw = width / {L:2}, best = {INF}, bound = {INF}, slack;
    {R} t[{P}_CLEARANCE_SAMPLES], low[{P}_CLEARANCE_SAMPLES];
    int k;
    for (k = 0; k < samples; k++) {
        t[k] = horizon_s * ({R})k / ({R})(samples - 1);
        low[k] = {L:0};
        if ({SEARCH}) {
            low[k] = {p}gap_at(x0, y0, vx, vy, hl, hw, radius_m, t[k], 0, &slack);
            bound = {p}pymin(bound, low[k] + slack);
            low[k] -= slack;
        }
    }
    for (k = 0; k < samples; k++) {
        if (!{SEARCH} || low[k] <= bound) best = {p}pymin(best, {p}gap_at(x0, y0, vx, vy, hl, hw, radius_m, t[k], 1, &slack));
    }
    return best;
}""",
    "_dodge_preference": """\
/* Sort key for the two ways out of an obstacle's path (larger is better), lexicographic:
 * (away from near equipment in 45-deg steps, forward, toward the fault's side, left) */
static void {p}dodge_preference({R} direction_deg, {R} theta_fault_deg, {R} theta_boundary_deg, int wall_near,
                                {R} key[4])
{
    {R} away_from_wall = wall_near ? {m:fabs}({p}wrap_deg(direction_deg - theta_boundary_deg)) : {L:0};
    key[0] = {m:rint}(away_from_wall / {L:45});  /* Python's round(): half to even */
    key[1] = {m:cos}({p}radians(direction_deg)) > {FORWARD} ? {L:1} : {L:0};  /* round(forward, 6) > 0.05 */
    key[2] = {m:fabs}(theta_fault_deg) > {L:1}
        ? {m:copysign}({L:1}, direction_deg) * {m:copysign}({L:1}, theta_fault_deg) : {L:0};
    key[3] = direction_deg >= {L:0} ? {L:1} : {L:0};
}""",
    "dodge_direction_deg": """\
/* theta_dodge: which way to move to pass a moving obstacle (deg, robot frame), and *side, the side
 * of its relative path chosen (+1: the relative velocity turned +90 deg). Carry on (the robot at
 * its intended velocity) unless that leaves less than needed_m; then stop if that keeps needed_m,
 * or if standing is not touched and keeps more. Within tie_m of the path: the committed side
 * (0: none), else the preferred one (dodge_preference; equal keys: +1). */
static {R} {p}dodge_direction_deg({R} rx, {R} ry, {R} obs_vx, {R} obs_vy, {R} int_vx, {R} int_vy,
                                 {R} heading_rad, {R} clearance_go_m, {R} clearance_stop_m, {R} needed_m,
                                 {R} tie_m, {R} theta_fault_deg, {R} theta_boundary_deg, int wall_near,
                                 int committed, int *side)
{
    int stop = clearance_go_m < needed_m
        && (clearance_stop_m >= needed_m || clearance_stop_m > {p}pymax(clearance_go_m, {L:0}));
    {R} ux = stop ? obs_vx : obs_vx - int_vx, uy = stop ? obs_vy : obs_vy - int_vy;
    {R} speed = {p}pyhypot(ux, uy), miss, left_normal, by_side[2], key_left[4], key_right[4];
    int k;
    if (speed < {L:1e-09}) {
        *side = committed ? committed : 1;
        return {p}wrap_deg({p}degrees({m:atan2}(ry, rx) - heading_rad));
    }
    miss = (ux * ry - uy * rx) / speed;  /* signed distance of the robot from the relative path */
    left_normal = {p}wrap_deg({p}degrees({m:atan2}(ux, -uy) - heading_rad));  /* u turned +90 deg */
    by_side[0] = left_normal;                               /* side +1 */
    by_side[1] = {p}wrap_deg(left_normal + {L:180});      /* side -1 */
    if ({m:fabs}(miss) > tie_m) {
        *side = miss > {L:0} ? 1 : -1;
    } else if (committed == 1 || committed == -1) {
        *side = committed;
    } else {
        {p}dodge_preference(by_side[0], theta_fault_deg, theta_boundary_deg, wall_near, key_left);
        {p}dodge_preference(by_side[1], theta_fault_deg, theta_boundary_deg, wall_near, key_right);
        for (k = 0; k < 3 && key_right[k] == key_left[k]; k++) continue;
        *side = key_right[k] > key_left[k] ? -1 : 1;  /* max() keeps the first of equals: +1 */
    }
    return by_side[*side == 1 ? 0 : 1];
}""",
    "_can_cross": """\
/* Whether a turn toward side at PASS_TURN_RADIUS_M keeps the footprint PASS_CLEARANCE_M off the
 * obstacle: its outermost corner sweeps hypot(R + w/2, l/2) about the turn's centre (0, side R). */
static int {p}can_cross({R} theta_obs_deg, {R} centre_distance_m, {R} radius_m, int side, {R} half_width_m,
                        {R} half_length_m)
{
    {R} x = centre_distance_m * {m:cos}({p}radians(theta_obs_deg));
    {R} y = centre_distance_m * {m:sin}({p}radians(theta_obs_deg));
    {R} swept = {p}pyhypot({P}_PASS_TURN_RADIUS_M + half_width_m, half_length_m);
    return {p}pyhypot(x, y - side * {P}_PASS_TURN_RADIUS_M) >= swept + radius_m + {P}_PASS_CLEARANCE_M;
}""",
    "static_pass_side": """\
/* Which side of a still obstacle to pass it on: +1 its left, -1 its right. In order: the fault's
 * side when the fault's direction lies beyond the obstacle on that side, clear of it (across the
 * obstacle's front only if can_cross); the only open side when an equipment wall closes the other
 * (the gap between obstacle and wall narrower than margin + w/2 + clearance + PASS_GAP_SLACK_M)
 * and, across the obstacle's front, a turn that way clears it (can_cross); the natural side when the obstacle is
 * PASS_TIE_DEG or more off the heading; else the side whose full-lock turn leaves the more room
 * (turn_left_m, turn_right_m: swept_turn_clearance_m) when they differ by PASS_TURN_PREFER_M; else
 * the fault's side of the obstacle (0: left). */
static int {p}static_pass_side({R} theta_obs_deg, {R} theta_fault_deg, {R} centre_distance_m, {R} radius_m,
                               const {p}wall *walls, int n_walls, {R} half_width_m, {R} half_length_m,
                               {R} protection_margin_m, {R} turn_left_m, {R} turn_right_m)
{
    int natural = theta_obs_deg >= {L:0} ? -1 : 1, fault = theta_fault_deg - theta_obs_deg >= {L:0} ? 1 : -1;
    int closed_left = 0, closed_right = 0, open_side, k;
    {R} block = {p}wrap_deg(theta_fault_deg - theta_obs_deg), needed, across, gap, bearing;
    {R} reach = (radius_m + half_width_m + {P}_PASS_CLEARANCE_M) / {p}pymax(centre_distance_m, {L:1e-09});
    {R} half_angle = {p}degrees({m:asin}({p}pymin({L:1}, reach)));
    if ({m:fabs}(block) >= half_angle + {P}_PASS_FAULT_CLEAR_DEG
        && (fault == natural
            || {p}can_cross(theta_obs_deg, centre_distance_m, radius_m, fault, half_width_m, half_length_m))) {
        return fault;
    }
    needed = protection_margin_m + half_width_m + {P}_PASS_CLEARANCE_M + {P}_PASS_GAP_SLACK_M;
    for (k = 0; k < n_walls; k++) {
        bearing = {p}degrees(walls[k].bearing);
        across = {m:sin}({p}radians(bearing - theta_obs_deg));
        gap = walls[k].distance - centre_distance_m * {m:cos}({p}radians(theta_obs_deg - bearing)) - radius_m;
        if ({m:fabs}(across) > {L:0.5} && gap < needed) {
            if (across > {L:0}) closed_left = 1; else closed_right = 1;
        }
    }
    if (closed_left != closed_right) {
        open_side = closed_left ? -1 : 1;
        if (open_side == natural
            || {p}can_cross(theta_obs_deg, centre_distance_m, radius_m, open_side, half_width_m, half_length_m)) {
            return open_side;
        }
    }
    if ({m:fabs}(theta_obs_deg) >= {P}_PASS_TIE_DEG) return natural;
    if ({m:fabs}(turn_left_m - turn_right_m) >= {P}_PASS_TURN_PREFER_M) return turn_left_m > turn_right_m ? 1 : -1;
    return fault;
}""",
    "turn_samples": """\
/* The heading changes swept_turn_clearance_m looks at: cos and sin of phi = 0, step_deg, ... up
 * to max_turn_deg, at most `capacity` of them (the generator sizes it from the hierarchy); their
 * number. */
static int {p}turn_samples({R} max_turn_deg, {R} step_deg, {R} *cos_k, {R} *sin_k, int capacity)
{
    int count = (int){m:floor}(max_turn_deg / step_deg + {L:1e-09}) + 1, k;
    if (count > capacity) count = capacity;
    for (k = 0; k < count; k++) {
        cos_k[k] = {m:cos}({p}radians(({R})k * step_deg));
        sin_k[k] = {m:sin}({p}radians(({R})k * step_deg));
    }
    return count;
}""",
    "swept_turn_clearance_m": """\
/* Least gap between a still obstacle and the footprint (length x width, centred on the robot's
 * centre) as the robot turns at full lock toward side (+1 left, -1 right) about the turning
 * centre at turning_radius_m beside the rear axle, looked at after each of the `count` heading
 * changes (turn_samples). (rx, ry) = robot centre minus obstacle centre, world. */
static {R} {p}swept_turn_clearance_m({R} rx, {R} ry, {R} heading_rad, {R} radius_m, {R} length, {R} width,
                                    int side, {R} turning_radius_m, {R} rear_axle_behind_centre_m,
                                    const {R} *cos_k, const {R} *sin_k, int count)
{
    {R} c = {m:cos}(heading_rad), s_ = {m:sin}(heading_rad), qx = -rx, qy = -ry;
    {R} x0 = qx * c + qy * s_, y0 = -qx * s_ + qy * c;  /* obstacle in the robot frame */
    {R} cx = -rear_axle_behind_centre_m, cy = ({R})side * turning_radius_m;  /* turning centre */
    {R} ux = x0 - cx, uy = y0 - cy, hl = length / {L:2}, hw = width / {L:2}, best = {INF};
    {R} sk, x, y, dx, dy, ex, ey;
    int k;
    for (k = 0; k < count; k++) {
        sk = ({R})side * sin_k[k];
        x = cx + ux * cos_k[k] + uy * sk;
        y = cy - ux * sk + uy * cos_k[k];
        dx = {m:fabs}(x) - hl;
        dy = {m:fabs}(y) - hw;
        ex = {p}pymax(dx, {L:0});
        ey = {p}pymax(dy, {L:0});
        best = {p}pymin(best, {m:sqrt}(ex * ex + ey * ey) + {p}pymin({p}pymax(dx, dy), {L:0}) - radius_m);
    }
    return best;
}""",
    "dodge_clear_of_equipment_deg": """\
/* theta_dodge kept out of near equipment: a way out that moves the robot (|dodge| < 112.5) within
 * 90 deg of the equipment's bearing becomes 0 (carry on) if that keeps needed_m, else 180 (brake)
 * if standing keeps more, else stays. */
static {R} {p}dodge_clear_of_equipment_deg({R} dodge_deg, {R} theta_boundary_deg, int wall_near,
                                           {R} clearance_go_m, {R} clearance_stop_m, {R} needed_m)
{
    if (!wall_near || {m:fabs}(dodge_deg) >= {L:112.5}
        || {m:fabs}({p}wrap_deg(dodge_deg - theta_boundary_deg)) >= {L:90}) return dodge_deg;
    if (clearance_go_m >= needed_m) return {L:0};
    if (clearance_stop_m > clearance_go_m) return {L:180};
    return dodge_deg;
}""",
}

# What the formulas stand on (Python's float %, math.degrees and math.radians).
BASICS = """\
/* Python's a % b for floats: the result takes the sign of b. */
static {R} {p}pymod({R} a, {R} b)
{
    {R} m = {m:fmod}(a, b);
    if (m != {L:0}) {
        if ((b < {L:0}) != (m < {L:0})) m += b;
    } else {
        m = b < {L:0} ? -{L:0} : {L:0};
    }
    return m;
}

/* math.degrees and math.radians: x * (180 / pi), x * (pi / 180). */
static {R} {p}degrees({R} rad) { return rad * ({L:180} / {L:3.141592653589793}); }
static {R} {p}radians({R} deg) { return deg * ({L:3.141592653589793} / {L:180}); }

/* Python's min(a, b) and max(a, b): the first argument unless the second is smaller (larger). */
static {R} {p}pymin({R} a, {R} b) { return b < a ? b : a; }
static {R} {p}pymax({R} a, {R} b) { return b > a ? b : a; }

/* geometry.norm: |(dx, dy)| as sqrt(dx^2 + dy^2), the simulator's distances. */
static {R} {p}norm({R} dx, {R} dy) { return {m:sqrt}(dx * dx + dy * dy); }"""

# Python's math.hypot, which preprocessing.py uses where geometry.norm is not: correctly rounded
# (CPython's vector_norm), where the C library's hypot is not (glibc 2.36 differs in the last bit
# about once in 500 pairs). In float nothing is promised to the bit and hypotf serves.
HYPOT = {
    "double": """\
/* Python's math.hypot(x, y) to the bit (CPython's vector_norm): scaled by a power of two, the
 * squares summed as double-length numbers, a square root and one differential correction. The
 * C library's hypot is not correctly rounded and differs in the last bit about once in 500.
 * Products are split by Dekker (no fma needed); build without contraction (-ffp-contract=off,
 * GCC's default for -std=c99). predicted_clearance_m calls it 82 times per moving obstacle,
 * mostly with one side 0 (the obstacle beside or ahead of the footprint): that is |x|, at once. */
typedef struct { double hi, lo; } {p}double_length;

static {p}double_length {p}exact_product(double x, double y)
{
    {p}double_length r;
    double cx = 134217729.0 * x, cy = 134217729.0 * y;  /* 2^27 + 1: Veltkamp's split */
    double xh = cx - (cx - x), xl = x - xh, yh = cy - (cy - y), yl = y - yh;
    r.hi = x * y;
    r.lo = xl * yl - (((r.hi - xh * yh) - xl * yh) - xh * yl);
    return r;
}

static {p}double_length {p}fast_sum(double a, double b)  /* |a| >= |b| */
{
    {p}double_length r;
    r.hi = a + b;
    r.lo = (a - r.hi) + b;
    return r;
}

static double {p}pyhypot(double x, double y)
{
    double v[2], max, scale, csum = 1.0, frac1 = 0.0, frac2 = 0.0, h, tiny = 1.0;
    {p}double_length pr, sm;
    int e, k;
    v[0] = fabs(x);
    v[1] = fabs(y);
    max = v[1] > v[0] ? v[1] : v[0];
    if (isinf(v[0]) || isinf(v[1])) return HUGE_VAL;
    if (isnan(v[0]) || isnan(v[1])) return v[0] + v[1];
    if (v[0] == 0.0 || v[1] == 0.0) return max;  /* what the steps below give: |x| is exact (tested) */
    frexp(max, &e);
    if (e < -1023) {  /* subnormal: scale up by 2^1022 first */
        tiny = 2.2250738585072014e-308;
        v[0] /= tiny;
        v[1] /= tiny;
        max /= tiny;
        frexp(max, &e);
    }
    scale = ldexp(1.0, -e);
    for (k = 0; k < 2; k++) {
        pr = {p}exact_product(v[k] * scale, v[k] * scale);
        sm = {p}fast_sum(csum, pr.hi);
        csum = sm.hi;
        frac1 += pr.lo;
        frac2 += sm.lo;
    }
    h = sqrt(csum - 1.0 + (frac1 + frac2));
    pr = {p}exact_product(-h, h);
    sm = {p}fast_sum(csum, pr.hi);
    csum = sm.hi;
    frac1 += pr.lo;
    frac2 += sm.lo;
    h += (csum - 1.0 + (frac1 + frac2)) / (2.0 * h);
    return tiny * (h / scale);
}""",
    "float": """\
/* Python's math.hypot (correctly rounded in double); in float hypotf. */
static float {p}pyhypot(float x, float y) { return hypotf(x, y); }""",
}
