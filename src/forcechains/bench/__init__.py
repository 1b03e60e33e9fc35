"""Speed against error of a protocol, and the cost model of a sweep."""
