// A right Bresenham in Python for every octant, ties to the pixel left of the line as ours: what
// the Python e2e spec and the Python page bench both check.
export const RIGHT_LINE = `def line(x1, y1, x2, y2, setPixel):
    dx, dy = abs(x2 - x1), abs(y2 - y1)
    sx = 1 if x2 >= x1 else -1
    sy = 1 if y2 >= y1 else -1
    x, y = x1, y1
    if dx >= dy:
        tie = -1 if sx > 0 else 0
        e = 2 * dy - dx
        for i in range(dx + 1):
            setPixel(x, y)
            if e > tie:
                y += sy
                e -= 2 * dx
            e += 2 * dy
            x += sx
    else:
        tie = -1 if sx < 0 else 0
        e = 2 * dx - dy
        for i in range(dy + 1):
            setPixel(x, y)
            if e > tie:
                x += sx
                e -= 2 * dy
            e += 2 * dx
            y += sy
`;
