// Mat4 against a plain double-precision reference written out here.

#include "math/mat4.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <random>

namespace swgl {
namespace {

// Row-major double reference: ref[row][col].
using RefMat = std::array<std::array<double, 4>, 4>;

RefMat toRef(const Mat4& m) {
    RefMat r{};
    for (int row = 0; row < 4; ++row)
        for (int col = 0; col < 4; ++col)
            r[row][col] = m.at(row, col);
    return r;
}

RefMat refMultiply(const RefMat& a, const RefMat& b) {
    RefMat r{};
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            for (int k = 0; k < 4; ++k)
                r[i][j] += a[i][k] * b[k][j];
    return r;
}

// Cofactor expansion: a different algorithm from the one under test.
double minor3(const RefMat& m, int skipRow, int skipCol) {
    double sub[3][3];
    for (int r = 0, sr = 0; r < 4; ++r) {
        if (r == skipRow) continue;
        for (int c = 0, sc = 0; c < 4; ++c) {
            if (c == skipCol) continue;
            sub[sr][sc++] = m[r][c];
        }
        ++sr;
    }
    return sub[0][0] * (sub[1][1] * sub[2][2] - sub[1][2] * sub[2][1]) -
           sub[0][1] * (sub[1][0] * sub[2][2] - sub[1][2] * sub[2][0]) +
           sub[0][2] * (sub[1][0] * sub[2][1] - sub[1][1] * sub[2][0]);
}

RefMat refInverse(const RefMat& m, double* determinant) {
    double det = 0;
    for (int c = 0; c < 4; ++c)
        det += (c % 2 ? -1 : 1) * m[0][c] * minor3(m, 0, c);
    RefMat r{};
    for (int row = 0; row < 4; ++row)
        for (int col = 0; col < 4; ++col)
            r[col][row] = ((row + col) % 2 ? -1 : 1) * minor3(m, row, col) / det;
    *determinant = det;
    return r;
}

Mat4 randomMatrix(std::mt19937& rng) {
    std::uniform_real_distribution<float> value(-4.0f, 4.0f);
    Mat4 m{};
    for (float& e : m.m)
        e = value(rng);
    return m;
}

void expectNear(const Mat4& actual, const RefMat& expected, double tolerance) {
    for (int row = 0; row < 4; ++row)
        for (int col = 0; col < 4; ++col)
            EXPECT_NEAR(actual.at(row, col), expected[row][col], tolerance)
                << "row " << row << " col " << col;
}

TEST(Mat4, IdentityAndStorageOrder) {
    const Mat4 identity = Mat4::identity();
    EXPECT_TRUE(identity.isIdentity());
    const double values[16] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16.1};
    const Mat4 m = Mat4::fromColumnMajor(values);
    EXPECT_FALSE(m.isIdentity());
    EXPECT_EQ(m.at(1, 0), 2.0f); // column-major: m[col * 4 + row]
    EXPECT_EQ(m.at(0, 1), 5.0f);
    EXPECT_EQ(m.at(3, 3), static_cast<float>(16.1));
    EXPECT_EQ(m.transposed().at(0, 1), 2.0f);
}

TEST(Mat4, ProductMatchesDoubleReference) {
    std::mt19937 rng(1);
    for (int trial = 0; trial < 200; ++trial) {
        const Mat4 a = randomMatrix(rng), b = randomMatrix(rng);
        expectNear(a * b, refMultiply(toRef(a), toRef(b)), 1e-4);
    }
}

TEST(Mat4, ProductSumsLeftToRightInFloat) {
    // 1e8 + 1 - 1e8 loses the 1 in float only when summed left to right.
    Mat4 a{}, b = Mat4::identity();
    a.m[0] = 1e8f;  // A(0,0)
    a.m[4] = 1.0f;  // A(0,1)
    a.m[8] = -1e8f; // A(0,2)
    b.m[1] = 1.0f;  // B(1,0)
    b.m[2] = 1.0f;  // B(2,0)
    EXPECT_EQ((a * b).at(0, 0), 0.0f);
}

TEST(Mat4, TransformAndTransformRow) {
    std::mt19937 rng(2);
    const Mat4 m = randomMatrix(rng);
    const Vec4 v{0.5f, -1.25f, 2.0f, 1.0f};
    const RefMat r = toRef(m);
    const Vec4 column = m.transform(v), row = m.transformRow(v);
    for (int i = 0; i < 4; ++i) {
        const double expectedColumn = r[i][0] * v.x + r[i][1] * v.y + r[i][2] * v.z + r[i][3] * v.w;
        const double expectedRow = v.x * r[0][i] + v.y * r[1][i] + v.z * r[2][i] + v.w * r[3][i];
        EXPECT_NEAR(column[i], expectedColumn, 1e-5);
        EXPECT_NEAR(row[i], expectedRow, 1e-5);
    }
}

TEST(Mat4, InverseMatchesCofactorReference) {
    std::mt19937 rng(3);
    int tested = 0;
    while (tested < 200) {
        const Mat4 m = randomMatrix(rng);
        double det = 0;
        const RefMat expected = refInverse(toRef(m), &det);
        if (std::fabs(det) < 1.0) continue; // keep the reference well conditioned
        Mat4 inverse{};
        ASSERT_TRUE(m.inverse(&inverse));
        expectNear(inverse, expected, 1e-4 * std::max(1.0, 100.0 / std::fabs(det)));
        expectNear(m * inverse, toRef(Mat4::identity()), 1e-3);
        Mat4 roundTrip{};
        ASSERT_TRUE(inverse.inverse(&roundTrip));
        expectNear(roundTrip, toRef(m), 1e-3);
        ++tested;
    }
}

TEST(Mat4, InverseOfExactCases) {
    Mat4 inverse{};
    ASSERT_TRUE(Mat4::scaling(2, 4, 0.5f).inverse(&inverse));
    EXPECT_EQ(inverse.at(0, 0), 0.5f);
    EXPECT_EQ(inverse.at(1, 1), 0.25f);
    EXPECT_EQ(inverse.at(2, 2), 2.0f);
    ASSERT_TRUE(Mat4::translation(3, -7, 0.125f).inverse(&inverse));
    EXPECT_EQ(inverse.at(0, 3), -3.0f);
    EXPECT_EQ(inverse.at(1, 3), 7.0f);
    EXPECT_EQ(inverse.at(2, 3), -0.125f);
}

TEST(Mat4, SingularInverseFailsAndLeavesOutput) {
    Mat4 singular = Mat4::identity();
    singular.m[5] = 0.0f;
    Mat4 out = Mat4::translation(1, 2, 3);
    EXPECT_FALSE(singular.inverse(&out));
    EXPECT_EQ(out.at(0, 3), 1.0f);
    Mat4 rankTwo{};
    rankTwo.m[0] = 1;
    rankTwo.m[1] = 2;
    rankTwo.m[4] = 2;
    rankTwo.m[5] = 4; // columns 0 and 1 parallel
    rankTwo.m[10] = 1;
    rankTwo.m[15] = 1;
    EXPECT_FALSE(rankTwo.inverse(&out));
    Mat4 withNan = Mat4::identity();
    withNan.m[0] = NAN;
    EXPECT_FALSE(withNan.inverse(&out));
}

// GL 1.5 section 2.11.2, written in double from the normalised axis.
RefMat refRotation(double degrees, double x, double y, double z) {
    const double len = std::sqrt(x * x + y * y + z * z);
    x /= len, y /= len, z /= len;
    const double a = degrees * std::numbers::pi / 180.0, c = std::cos(a), s = std::sin(a);
    RefMat r{};
    r[0] = {x * x * (1 - c) + c, x * y * (1 - c) - z * s, x * z * (1 - c) + y * s, 0};
    r[1] = {y * x * (1 - c) + z * s, y * y * (1 - c) + c, y * z * (1 - c) - x * s, 0};
    r[2] = {x * z * (1 - c) - y * s, y * z * (1 - c) + x * s, z * z * (1 - c) + c, 0};
    r[3] = {0, 0, 0, 1};
    return r;
}

TEST(Mat4, RotationMatchesSpecFormula) {
    std::mt19937 rng(4);
    std::uniform_real_distribution<float> value(-3.0f, 3.0f);
    for (int trial = 0; trial < 200; ++trial) {
        const float angle = value(rng) * 120.0f, x = value(rng), y = value(rng), z = value(rng);
        if (std::sqrt(x * x + y * y + z * z) < 0.1f) continue;
        expectNear(Mat4::rotation(angle, x, y, z), refRotation(angle, x, y, z), 1e-5);
    }
    for (const auto& axis : {std::array<float, 3>{0, 0, 3}, {0, -2, 0}, {5, 0, 0}, {0, 0, -1}})
        expectNear(Mat4::rotation(37, axis[0], axis[1], axis[2]), refRotation(37, axis[0], axis[1], axis[2]),
                   1e-6);
}

TEST(Mat4, AxisAlignedRotationUsesExactSineAndCosine) {
    // Mesa skips normalisation for coordinate axes: the entries are sinf/cosf themselves.
    const float radians = static_cast<float>(30.0f * std::numbers::pi / 180.0);
    const Mat4 m = Mat4::rotation(30.0f, 0, 0, 7);
    EXPECT_EQ(m.at(0, 0), std::cos(radians));
    EXPECT_EQ(m.at(1, 0), std::sin(radians));
    EXPECT_EQ(m.at(0, 1), -std::sin(radians));
    EXPECT_EQ(m.at(2, 2), 1.0f);
    const Mat4 negative = Mat4::rotation(30.0f, -1, 0, 0);
    EXPECT_EQ(negative.at(2, 1), -std::sin(radians));
}

TEST(Mat4, DegenerateAxisGivesIdentity) {
    EXPECT_TRUE(Mat4::rotation(45, 0, 0, 0).isIdentity());
    EXPECT_TRUE(Mat4::rotation(45, 5e-5f, 5e-5f, 0).isIdentity()); // |axis| <= 1e-4: Mesa ignores it
    EXPECT_FALSE(Mat4::rotation(45, 2e-4f, 2e-4f, 0).isIdentity());
}

TEST(Mat4, FrustumAndOrthoMatchSpec) {
    const double l = -1.5, r = 2.0, b = -1.0, t = 0.75, n = 0.5, f = 40.0;
    RefMat frustum{};
    frustum[0] = {2 * n / (r - l), 0, (r + l) / (r - l), 0};
    frustum[1] = {0, 2 * n / (t - b), (t + b) / (t - b), 0};
    frustum[2] = {0, 0, -(f + n) / (f - n), -2 * f * n / (f - n)};
    frustum[3] = {0, 0, -1, 0};
    expectNear(Mat4::frustum(l, r, b, t, n, f), frustum, 1e-5);
    RefMat ortho{};
    ortho[0] = {2 / (r - l), 0, 0, -(r + l) / (r - l)};
    ortho[1] = {0, 2 / (t - b), 0, -(t + b) / (t - b)};
    ortho[2] = {0, 0, -2 / (f - n), -(f + n) / (f - n)};
    ortho[3] = {0, 0, 0, 1};
    expectNear(Mat4::ortho(l, r, b, t, n, f), ortho, 1e-6);
}

TEST(Mat4, OrthoMapsBoxCornersToNdc) {
    const Mat4 m = Mat4::ortho(0, 640, 0, 480, -1, 1);
    const Vec4 corner = m.transform({640, 480, -1, 1});
    EXPECT_FLOAT_EQ(corner.x, 1.0f);
    EXPECT_FLOAT_EQ(corner.y, 1.0f);
    EXPECT_FLOAT_EQ(corner.z, 1.0f);
    const Vec4 origin = m.transform({0, 0, 1, 1});
    EXPECT_FLOAT_EQ(origin.x, -1.0f);
    EXPECT_FLOAT_EQ(origin.z, -1.0f);
}

TEST(Vec, CrossNormalizeLerp) {
    const Vec3 z = cross(Vec3{1, 0, 0}, Vec3{0, 1, 0});
    EXPECT_EQ(z.z, 1.0f);
    EXPECT_FLOAT_EQ(length(normalize(Vec3{3, 4, 0})), 1.0f);
    EXPECT_EQ(normalize(Vec3{0, 0, 0}).x, 0.0f);
    EXPECT_EQ(lerp(2.0f, 6.0f, 0.0f), 2.0f);
    EXPECT_EQ(lerp(2.0f, 6.0f, 0.25f), 3.0f);
}

} // namespace
} // namespace swgl
