// fuzzyforce command line: replaced by the full app as the core lands
int main() { return 0; }
