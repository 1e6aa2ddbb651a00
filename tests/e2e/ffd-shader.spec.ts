import { expect, test } from '@playwright/test';

// The vertex-shader FFD chunk and the CPU reference deform the same 1024 vertices alike.
for (const seed of [1, 7, 2024]) {
  test(`shader FFD matches the CPU reference (seed ${seed})`, async ({ page }) => {
    await page.goto(`/tests/harness/ffd-check.html?seed=${seed}`);
    const result = page.locator('#result');
    await expect(result).not.toHaveText('running');
    const report = JSON.parse((await result.textContent())!);
    expect(report.error).toBeUndefined();
    expect(report.written).toBe(1024);
    // A real deformation happened (up to ~0.1 units), and both sides agree to float precision.
    expect(report.maxDisplacement).toBeGreaterThan(0.02);
    expect(report.maxPositionError).toBeLessThan(1e-4);
    expect(report.maxNormalError).toBeLessThan(1e-3);
  });
}
