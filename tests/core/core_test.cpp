// Core utilities: random streams, sampling warps, discrete distributions, the thread pool.
#include "core/discrete_distribution.h"
#include "core/rng.h"
#include "core/sampling.h"
#include "core/thread_pool.h"

#include <atomic>
#include <chrono>
#include <gtest/gtest.h>
#include <stdexcept>
#include <thread>

namespace ls {
namespace {

TEST(Rng, StreamsAreReproducibleAndDistinct) {
    Rng a(1, 2), b(1, 2), c(1, 3);
    bool differs = false;
    for (int i = 0; i < 100; ++i) {
        const uint32_t x = a.next();
        EXPECT_EQ(x, b.next());
        differs = differs || x != c.next();
    }
    EXPECT_TRUE(differs);
}

TEST(Rng, UniformMeanAndRange) {
    Rng rng(9, 9);
    double sum = 0;
    constexpr int n = 1'000'000;
    for (int i = 0; i < n; ++i) {
        const float u = rng.uniform();
        ASSERT_GE(u, 0.0f);
        ASSERT_LT(u, 1.0f);
        sum += u;
    }
    // Standard error of the mean of U(0,1): 1 / sqrt(12 n) = 2.9e-4; allow 5 sigma.
    EXPECT_NEAR(sum / n, 0.5, 1.5e-3);
}

TEST(Sampling, CosineHemisphereHasMeanCosineTwoThirds) {
    Rng rng(3, 4);
    double sum = 0;
    constexpr int n = 400'000;
    for (int i = 0; i < n; ++i) {
        const Vec3 d = sampleCosineHemisphere(rng.uniform(), rng.uniform());
        ASSERT_NEAR(length(d), 1.0f, 1e-4f);
        sum += d.z;
    }
    // E[cos] = 2/3, variance 1/2 - 4/9 = 1/18: standard error 3.7e-4.
    EXPECT_NEAR(sum / n, 2.0 / 3.0, 2e-3);
}

TEST(Sampling, ConeStaysInsideItsAngle) {
    Rng rng(5, 6);
    for (int i = 0; i < 10000; ++i) {
        const Vec3 d = sampleUniformCone(rng.uniform(), rng.uniform(), 0.8f);
        ASSERT_GE(d.z, 0.8f - 1e-6f);
    }
}

TEST(DiscreteDistribution, SamplesInProportionAndSkipsZeros) {
    const std::vector<double> w = {1, 0, 3};
    DiscreteDistribution d(w);
    EXPECT_DOUBLE_EQ(d.probability(0), 0.25);
    EXPECT_DOUBLE_EQ(d.probability(1), 0.0);
    int counts[3] = {};
    Rng rng(1, 1);
    for (int i = 0; i < 100000; ++i) {
        ++counts[d.sample(rng.uniform())];
    }
    EXPECT_EQ(counts[1], 0);
    EXPECT_NEAR(counts[0] / 100000.0, 0.25, 0.007); // 5 standard errors
    EXPECT_EQ(d.sample(0.0f), 0u);
}

TEST(ThreadPool, RunsEveryItemOnceOnEveryThreadCount) {
    for (unsigned threads : {1u, 2u, 3u}) {
        ThreadPool pool(threads);
        std::vector<std::atomic<int>> seen(1000);
        for (int round = 0; round < 5; ++round) {
            pool.parallelFor(seen.size(), [&](size_t i, unsigned t) {
                ASSERT_LT(t, pool.size());
                ++seen[i];
            });
        }
        for (auto& s : seen) {
            ASSERT_EQ(s.load(), 5);
        }
    }
}

TEST(ThreadPool, AnExceptionReachesTheCallerOnlyAfterEveryRunningBodyReturned) {
    for (unsigned threads : {1u, 2u, 4u}) {
        ThreadPool pool(threads);
        std::atomic<int> running{0}, started{0};
        try {
            pool.parallelFor(1000, [&](size_t i, unsigned) {
                ++running;
                ++started;
                std::this_thread::sleep_for(std::chrono::microseconds(200));
                --running;
                if (i == 3) {
                    throw std::runtime_error("item 3");
                }
            });
            FAIL() << "the exception was swallowed";
        } catch (const std::runtime_error& e) {
            EXPECT_STREQ(e.what(), "item 3");
            EXPECT_EQ(running.load(), 0) << "a worker still ran the body";
        }
        EXPECT_LT(started.load(), 1000) << "items after the failure were not started";
        std::atomic<int> after{0};
        pool.parallelFor(100, [&](size_t, unsigned) { ++after; });
        EXPECT_EQ(after.load(), 100) << "the pool works after a failure";
    }
}

} // namespace
} // namespace ls
