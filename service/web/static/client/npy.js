/**
 * NumPy `.npy` files of float64, written and read without NumPy: a header (the magic
 * "\x93NUMPY", a version, the length of a Python-literal dict of `descr`, `fortran_order` and
 * `shape`, padded with spaces to a multiple of 64 bytes), then the array's numbers.
 */
const MAGIC = [0x93, 0x4e, 0x55, 0x4d, 0x50, 0x59]; // \x93NUMPY
const LITTLE_ENDIAN = new Uint8Array(new Uint16Array([1]).buffer)[0] === 1;
/** The header of a version 1.0 .npy file of little-endian float64 of `shape`. */
export function npyHeader(shape) {
    const dims = shape.length === 1 ? `${shape[0]},` : shape.join(", ");
    const dict = `{'descr': '<f8', 'fortran_order': False, 'shape': (${dims}), }`;
    // magic (6) + version (2) + length (2) + dict + padding + "\n", a multiple of 64.
    const total = Math.ceil((10 + dict.length + 1) / 64) * 64;
    const bytes = new Uint8Array(total);
    bytes.set(MAGIC, 0);
    bytes[6] = 1;
    bytes[7] = 0;
    new DataView(bytes.buffer).setUint16(8, total - 10, true);
    for (let i = 0; i < dict.length; i++)
        bytes[10 + i] = dict.charCodeAt(i);
    bytes.fill(0x20, 10 + dict.length, total - 1);
    bytes[total - 1] = 0x0a;
    return bytes;
}
/** The bytes of a .npy file of `values` (little-endian float64) of `shape`. */
export function npyBytes(values, shape) {
    const header = npyHeader(shape);
    const file = new Uint8Array(header.length + values.byteLength);
    file.set(header, 0);
    const data = new Uint8Array(values.buffer, values.byteOffset, values.byteLength);
    file.set(data, header.length);
    if (!LITTLE_ENDIAN)
        swap(file.subarray(header.length));
    return file;
}
function swap(bytes) {
    for (let at = 0; at + 8 <= bytes.length; at += 8) {
        for (let i = 0; i < 4; i++) {
            const a = bytes[at + i];
            bytes[at + i] = bytes[at + 7 - i];
            bytes[at + 7 - i] = a;
        }
    }
}
const DESCR = /'descr'\s*:\s*'([<>|=]f8)'/;
const FORTRAN = /'fortran_order'\s*:\s*(True|False)/;
const SHAPE = /'shape'\s*:\s*\(([^)]*)\)/;
/**
 * The float64 array of a .npy file (version 1.0, 2.0 or 3.0, either byte order, C or
 * Fortran order): a view of `bytes` where it can be (little-endian, C order, aligned), else a
 * copy. Throws an Error saying what is wrong with a file that is not one.
 */
export function readNpy(bytes) {
    if (bytes.length < 10 || MAGIC.some((b, i) => bytes[i] !== b)) {
        throw new Error("not a .npy file (no \\x93NUMPY magic)");
    }
    const major = bytes[6];
    const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
    let length;
    let start;
    if (major === 1) {
        length = view.getUint16(8, true);
        start = 10;
    }
    else if (major === 2 || major === 3) {
        if (bytes.length < 12)
            throw new Error("a .npy header cut short");
        length = view.getUint32(8, true);
        start = 12;
    }
    else {
        throw new Error(`.npy version ${major}.${bytes[7]}, not 1.0, 2.0 or 3.0`);
    }
    const offset = start + length;
    if (offset > bytes.length)
        throw new Error("a .npy header cut short");
    const header = new TextDecoder().decode(bytes.subarray(start, offset));
    const descr = DESCR.exec(header)?.[1];
    const fortran = FORTRAN.exec(header)?.[1];
    const dims = SHAPE.exec(header)?.[1];
    if (descr === undefined)
        throw new Error(`a .npy file not of float64: ${header.trim()}`);
    if (fortran === undefined || dims === undefined) {
        throw new Error(`a .npy header without fortran_order or shape: ${header.trim()}`);
    }
    const shape = dims
        .split(",")
        .map((d) => d.trim())
        .filter((d) => d !== "")
        .map((d) => {
        if (!/^[0-9]+$/.test(d))
            throw new Error(`a .npy shape of ${dims}`);
        return Number(d);
    });
    const count = shape.reduce((a, b) => a * b, 1);
    if (bytes.length - offset !== count * 8) {
        throw new Error(`a .npy file of shape (${dims}) whose data is not of that size`);
    }
    const big = descr.startsWith(">") || (descr.startsWith("=") && !LITTLE_ENDIAN);
    let values;
    const absolute = bytes.byteOffset + offset;
    if (big === !LITTLE_ENDIAN && absolute % 8 === 0) {
        values = new Float64Array(bytes.buffer, absolute, count);
    }
    else {
        const data = bytes.slice(offset);
        if (big === LITTLE_ENDIAN)
            swap(data);
        values = new Float64Array(data.buffer, 0, count);
    }
    if (fortran === "True" && shape.length > 1)
        values = fromFortran(values, shape);
    return { values, shape };
}
function fromFortran(values, shape) {
    const out = new Float64Array(values.length);
    const n = shape.length;
    const strides = new Array(n); // Fortran strides of each axis
    let stride = 1;
    for (let axis = 0; axis < n; axis++) {
        strides[axis] = stride;
        stride *= shape[axis];
    }
    const index = new Array(n).fill(0);
    for (let c = 0; c < out.length; c++) {
        let f = 0;
        for (let axis = 0; axis < n; axis++)
            f += index[axis] * strides[axis];
        out[c] = values[f];
        for (let axis = n - 1; axis >= 0; axis--) {
            index[axis] = index[axis] + 1;
            if (index[axis] < shape[axis])
                break;
            index[axis] = 0;
        }
    }
    return out;
}
