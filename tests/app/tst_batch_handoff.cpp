// BatchHandoff (app/batch_handoff.hpp): the producer/consumer split that
// `process` and the worker use over a whole recording. Everything handed
// over arrives once, in order, on the consumer thread; close() waits for it;
// a handoff dropped early (cancelled load) still joins.
#include "app/batch_handoff.hpp"

#include <QTest>

#include <thread>
#include <vector>

using footnav::app::BatchHandoff;

class TestBatchHandoff : public QObject {
  Q_OBJECT

 private slots:
  void everythingArrivesInOrderOnTheConsumer() {
    std::vector<int> got;
    std::thread::id consumer;
    const std::thread::id producer = std::this_thread::get_id();
    BatchHandoff<int> h(
        [&](const std::vector<int>& b) {
          consumer = std::this_thread::get_id();
          got.insert(got.end(), b.begin(), b.end());
        },
        100);
    for (int i = 0; i < 100'003; ++i) {
      h.buffer().push_back(i);
      if (i % 7 == 0) h.buffer().push_back(-i);  // a producer may add several at once
      h.handOverIfFull();
    }
    h.close();
    h.close();  // idempotent
    QVERIFY(consumer != producer);
    std::vector<int> want;
    for (int i = 0; i < 100'003; ++i) {
      want.push_back(i);
      if (i % 7 == 0) want.push_back(-i);
    }
    QCOMPARE(got.size(), want.size());
    QVERIFY(got == want);
  }

  void anEmptyRunAndAnEarlyDropBothEnd() {
    int batches = 0;
    {
      BatchHandoff<int> h([&](const std::vector<int>&) { ++batches; });
    }
    QCOMPARE(batches, 0);
    std::size_t seen = 0;
    {
      BatchHandoff<int> h([&](const std::vector<int>& b) { seen += b.size(); }, 10);
      for (int i = 0; i < 35; ++i) {
        h.buffer().push_back(i);
        h.handOverIfFull();
      }
    }  // no close(): the destructor hands over the rest and joins
    QCOMPARE(seen, std::size_t{35});
  }
};

QTEST_GUILESS_MAIN(TestBatchHandoff)
#include "tst_batch_handoff.moc"
