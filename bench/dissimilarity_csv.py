"""Reads the dissimilarity_<method>.csv files pcl_isomatch_retrieval writes (standard library only)."""
import csv


def read_matrix(path):
    """The shape names and the matrix, row by row, in the file's order."""
    with open(path, newline="") as f:
        table = list(csv.reader(f))
    return table[0][1:], [[float(x) for x in row[1:]] for row in table[1:]]
