#!/usr/bin/env python3
"""Amplitude spectra of a run's true world-frame acceleration and of its accelerometer's error.

Usage: scripts/imu_spectrum.py RUN_DIR   (a run written with `nodlab run ... --export`)

The truth is the second difference of ground_truth.tum's positions; the measurement is
export/imu.csv's specific force turned into the world frame by the IMU's own attitude, gravity
(9.81 m/s^2) removed. For each axis and each frequency it prints the peak amplitude [m/s^2] a
sinusoid would need to give the same power: Hann-windowed 8 s segments, half-overlapping, their
powers averaged. What an accelerometer filter must keep is the first block; what it may remove
is the second. Standard library only, so it runs wherever nodlab does.
"""
import csv
import math
import sys

FREQS_HZ = [0.125, 0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0, 5.0, 10.0, 20.0, 30.0, 40.0]
GRAVITY_MPS2 = 9.81


def true_acceleration(run_dir):
    rows = [list(map(float, line.split())) for line in open(run_dir + '/ground_truth.tum')]
    t = [r[0] for r in rows]
    p = [r[1:4] for r in rows]
    out_t, out_a = [], []
    for i in range(1, len(rows) - 1):
        dt = t[i + 1] - t[i]
        out_t.append(t[i])
        out_a.append([(p[i + 1][k] - 2 * p[i][k] + p[i - 1][k]) / dt / dt for k in range(3)])
    return out_t, out_a


def rotate(q, v):
    w, x, y, z = q
    tx, ty, tz = 2 * (y * v[2] - z * v[1]), 2 * (z * v[0] - x * v[2]), 2 * (x * v[1] - y * v[0])
    return [v[0] + w * tx + (y * tz - z * ty), v[1] + w * ty + (z * tx - x * tz),
            v[2] + w * tz + (x * ty - y * tx)]


def amplitude(x, axis, f_hz, fs_hz, n):
    power, count = 0.0, 0
    window = [0.5 - 0.5 * math.cos(2 * math.pi * m / (n - 1)) for m in range(n)]
    wsum = sum(window)
    for start in range(0, len(x) - n, n // 2):
        re = im = 0.0
        for m in range(n):
            phase = 2 * math.pi * f_hz * m / fs_hz
            v = window[m] * x[start + m][axis]
            re += v * math.cos(phase)
            im -= v * math.sin(phase)
        power += (re * re + im * im) * 4 / wsum / wsum
        count += 1
    return math.sqrt(power / count) if count else float('nan')


def main():
    if len(sys.argv) != 2:
        sys.exit('usage: imu_spectrum.py RUN_DIR (a run written with --export)')
    run_dir = sys.argv[1]
    truth_t, truth_a = true_acceleration(run_dir)
    imu = list(csv.DictReader(open(run_dir + '/export/imu.csv')))
    truth, error = [], []
    j = 0
    for row in imu:
        t = float(row['t_s'])
        if t < truth_t[0] or t > truth_t[-1]:
            continue
        while truth_t[j + 1] < t:
            j += 1
        w = (t - truth_t[j]) / (truth_t[j + 1] - truth_t[j])
        a_true = [truth_a[j][k] + w * (truth_a[j + 1][k] - truth_a[j][k]) for k in range(3)]
        f = [float(row['accel_%s_mps2' % c]) for c in 'xyz']
        a = rotate([float(row[c]) for c in ('qw', 'qx', 'qy', 'qz')], f)
        a[2] -= GRAVITY_MPS2
        truth.append(a_true)
        error.append([a[k] - a_true[k] for k in range(3)])
    fs_hz = (len(imu) - 1) / (float(imu[-1]['t_s']) - float(imu[0]['t_s']))
    n = int(round(8 * fs_hz))
    print('f_Hz        ' + ' '.join('%6.3g' % f for f in FREQS_HZ))
    for name, x in (('true', truth), ('error', error)):
        for axis in range(3):
            print('%-5s %s [m/s^2] ' % (name, 'xyz'[axis]) +
                  ' '.join('%6.3f' % amplitude(x, axis, f, fs_hz, n) for f in FREQS_HZ))


if __name__ == '__main__':
    main()
